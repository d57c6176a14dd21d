#include "snav/harness/campaign_merge.h"

#include <filesystem>
#include <iostream>

#include "snav/eval/result_store.h"
#include "snav/eval/suite_check.h"
#include "snav/harness/campaign_runner.h"
#include "snav/os/output_file.h"
#include "snav/sgraph/scene_error.h"

namespace snav::harness {

ShardResults read_shard_results(const std::vector<const eval::SuiteCase*>& cases,
                                const std::vector<std::string>& dirs,
                                const std::map<std::string, std::string>& fingerprints,
                                const std::string& suite_name) {
  std::map<std::string, const eval::SuiteCase*> by_id;
  for (const eval::SuiteCase* c : cases) by_id[c->id] = c;
  ShardResults out;
  for (const std::string& dir : dirs) {
    const std::string file = dir + "/results.jsonl";
    if (!std::filesystem::exists(file))
      throw std::invalid_argument("merge: " + file + " does not exist (give shard folders)");
    std::size_t cut = 0;
    for (auto& [id, j] : eval::read_results(file, &cut)) {
      if (!by_id.count(id))
        throw sgraph::SceneError({file, 0}, "case '" + id + "'", "is not in suite " + suite_name,
                                 "merge the shards of one suite");
      if (!made_from(j, fingerprints, id))
        throw sgraph::SceneError(
            {file, 0}, "case '" + id + "'",
            "was run from other inputs than this suite's (its scene, robot, settings, seed or "
            "build differ)",
            "merge with the suite the shards ran, or run that shard again");
      if (auto it = out.source.find(id); it != out.source.end())
        // The same case from two folders: the shards overlap, or a task ran twice.
        throw sgraph::SceneError({file, 0}, "case '" + id + "'",
                                 "is also in " + it->second + "/results.jsonl: the shards overlap",
                                 "merge the --shard I/N folders of one campaign, each once");
      out.source[id] = dir;
      out.results[id] = std::move(j);
    }
    if (cut) std::cerr << "merge: " << file << ": skipped " << cut << " cut-off line(s)\n";
  }
  return out;
}

CampaignTally merge_shards(const MergeSpec& a) {
  const eval::Suite suite = eval::load_suite(a.suite);
  if (a.update_baseline && a.baseline.empty())
    throw std::invalid_argument("--update-baseline needs --baseline FILE");
  std::map<std::string, const eval::SuiteCase*> by_id;
  std::vector<const eval::SuiteCase*> all;
  for (const eval::SuiteCase& c : suite.cases) {
    by_id[c.id] = &c;
    all.push_back(&c);
  }
  // A shard is an input: merging into one would rewrite what is being read.
  std::vector<std::string> inputs = suite_inputs(suite);
  inputs.insert(inputs.end(), a.shards.begin(), a.shards.end());
  os::check_outputs(
      {inputs,
       a.update_baseline ? std::vector<std::string>{a.baseline} : std::vector<std::string>{},
       {{a.out, campaign_writes()}}});
  const std::filesystem::path out = std::filesystem::absolute(a.out).lexically_normal();
  const std::map<std::string, std::string> fingerprints =
      fingerprint_cases(all, regress_settings());
  eval::Baseline baseline;
  if (!a.baseline.empty() && !(a.update_baseline && !std::filesystem::exists(a.baseline)))
    baseline = eval::read_baseline(a.baseline);
  const Judge judge = regress_judge(baseline, a.update_baseline);

  // Everything is read first: a shard of another suite, or of other inputs, is refused
  // before DIR changes.
  ShardResults shards = read_shard_results(all, a.shards, fingerprints, a.suite);
  for (auto& [id, j] : shards.results) {
    // Judged again here, by the suite's bounds and merge's --baseline. Without a --baseline
    // the shard's baseline comparison stands, as a failure only.
    if (!a.baseline.empty()) {
      record_verdict(judge, *by_id.at(id), j);
    } else if (const eval::CaseVerdict v = eval::check_case(*by_id.at(id), j, nullptr); !v.pass) {
      j.pass = false;
      j.failure = v.message;
    }
  }
  os::make_folder((out / "report").string());
  // Media follow their results into the merged report.
  for (const auto& [id, dir] : shards.source) {
    const std::filesystem::path from = std::filesystem::path(dir) / "report" / media_folder(id);
    const std::filesystem::path to = out / "report" / media_folder(id);
    if (!std::filesystem::exists(from)) continue;
    os::make_folder(to.string());
    std::filesystem::copy(from, to,
                          std::filesystem::copy_options::recursive |
                              std::filesystem::copy_options::overwrite_existing);
  }
  const CampaignTally tally = finish_campaign(suite, all, shards.results,
                                              {out.string(), a.baseline, a.update_baseline, {}});
  if (shards.results.size() < all.size())
    std::cerr << "merge: " << all.size() - shards.results.size()
              << " case(s) have no result (listed in junit.xml and the report)\n";
  return tally;
}

}  // namespace snav::harness
