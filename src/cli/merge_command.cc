#include "cli/merge_command.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "cli/campaign_report.h"
#include "cli/campaign_runner.h"
#include "cli/exit_codes.h"
#include "cli/output_file.h"
#include "snav/eval/result_store.h"
#include "snav/eval/suite.h"
#include "snav/sgraph/scene_error.h"

namespace snav::cli {

int merge_shards(const MergeArgs& a) {
  const eval::Suite suite = eval::load_suite(a.suite);
  if (a.update_baseline && a.baseline.empty())
    throw std::invalid_argument("--update-baseline needs --baseline FILE");
  std::map<std::string, const eval::SuiteCase*> by_id;
  for (const eval::SuiteCase& c : suite.cases) by_id[c.id] = &c;
  const std::filesystem::path out = std::filesystem::absolute(a.out).lexically_normal();
  std::vector<const eval::SuiteCase*> all;
  for (const eval::SuiteCase& c : suite.cases) all.push_back(&c);
  const std::map<std::string, std::string> fingerprints =
      fingerprint_cases(all, regress_settings());
  eval::Baseline baseline;
  if (!a.baseline.empty() && !(a.update_baseline && !std::filesystem::exists(a.baseline)))
    baseline = eval::read_baseline(a.baseline);
  const Judge judge = regress_judge(baseline, a.update_baseline);

  // Read everything first: a shard of another suite, or of other inputs, is refused before
  // DIR changes.
  std::map<std::string, nlohmann::json> results;
  std::map<std::string, std::string> source;
  for (const std::string& dir : a.shards) {
    const std::string file = dir + "/results.jsonl";
    if (!std::filesystem::exists(file))
      throw std::invalid_argument("merge: " + file + " does not exist (give shard folders)");
    std::size_t cut = 0;
    for (auto& [id, j] : eval::read_results(file, &cut)) {
      if (!by_id.count(id))
        throw sgraph::SceneError({file, 0}, "case '" + id + "'", "is not in suite " + a.suite,
                                 "merge the shards of one suite");
      if (!made_from(j, fingerprints, id))
        throw sgraph::SceneError(
            {file, 0}, "case '" + id + "'",
            "was run from other inputs than this suite's (its scene, robot, settings, seed or "
            "build differ)",
            "merge with the suite the shards ran, or run that shard again");
      if (auto it = source.find(id); it != source.end())
        // The same case from two folders: the shards overlap, or a task ran twice.
        throw sgraph::SceneError({file, 0}, "case '" + id + "'",
                                 "is also in " + it->second + "/results.jsonl: the shards overlap",
                                 "merge the --shard I/N folders of one campaign, each once");
      source[id] = dir;
      // Judged again here, by the suite's bounds and merge's --baseline: a shard's pass is
      // never taken on trust (a hand-edited or stale one would be). Without a --baseline the
      // shard's baseline comparison stands, as a failure only.
      if (!a.baseline.empty()) {
        record_verdict(judge, *by_id.at(id), j);
      } else if (const eval::CaseVerdict v = eval::check_case(*by_id.at(id), j, nullptr); !v.pass) {
        j["pass"] = false;
        j["failure"] = v.message;
      }
      results[id] = std::move(j);
    }
    if (cut) std::cerr << "merge: " << file << ": skipped " << cut << " cut-off line(s)\n";
  }
  make_folder((out / "report").string());
  // Media follow their results into the merged report.
  for (const auto& [id, dir] : source) {
    const std::filesystem::path from = std::filesystem::path(dir) / "report" / media_folder(id);
    const std::filesystem::path to = out / "report" / media_folder(id);
    if (!std::filesystem::exists(from) || std::filesystem::equivalent(dir, out)) continue;
    make_folder(to.string());
    std::filesystem::copy(from, to,
                          std::filesystem::copy_options::recursive |
                              std::filesystem::copy_options::overwrite_existing);
  }
  const int rc =
      finish_campaign(suite, all, results, {out.string(), a.baseline, a.update_baseline, {}});
  if (results.size() < all.size())
    std::cerr << "merge: " << all.size() - results.size()
              << " case(s) have no result (listed in junit.xml and the report)\n";
  return rc;
}

void add_merge_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Join shard folders of `snav regress --shard` into one campaign folder");
  cmd->add_option("suite", a->suite, "The suite the shards ran")->required();
  cmd->add_option("shards", a->shards, "Shard folders (each with results.jsonl)")->required();
  cmd->add_option("--out", a->out, "Merged folder: results.jsonl, junit.xml, report/")
      ->capture_default_str();
  cmd->add_option("--baseline", a->baseline, "Baseline file named in the report");
  cmd->add_flag("--update-baseline", a->update_baseline, "Rewrite --baseline from the merge");
  cmd->callback([a, &run] { run = [a] { return merge_shards(*a); }; });
}

}  // namespace snav::cli
