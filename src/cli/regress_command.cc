#include "cli/regress_command.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "cli/campaign_report.h"
#include "cli/case_runner.h"
#include "cli/exit_codes.h"
#include "cli/output_file.h"
#include "eval/baseline.h"
#include "eval/progress.h"
#include "eval/result_store.h"
#include "eval/suite.h"
#include "eval/suite_check.h"

namespace snav::cli {
namespace {

struct RegressArgs {
  std::string suite, out = "out/regress", shard, baseline, render = "failures";
  int jobs = 0;
  bool resume = false, update_baseline = false;
};

std::vector<const eval::SuiteCase*> shard_cases(const eval::Suite& suite, const std::string& text) {
  int shard = 0, shards = 1;
  char tail = 0;
  if (!text.empty() && (std::sscanf(text.c_str(), "%d/%d%c", &shard, &shards, &tail) != 2 ||
                        shards < 1 || shard < 0 || shard >= shards))
    throw std::invalid_argument("--shard '" + text + "': give I/N with 0 <= I < N");
  std::vector<const eval::SuiteCase*> out;
  for (std::size_t k = 0; k < suite.cases.size(); ++k)
    if (static_cast<int>(k % shards) == shard) out.push_back(&suite.cases[k]);
  return out;
}

int run_regress(const RegressArgs& a) {
  // Everything that can refuse the input does so before DIR is touched.
  const eval::Suite suite = eval::load_suite(a.suite);
  const std::vector<const eval::SuiteCase*> mine = shard_cases(suite, a.shard);
  const RenderPolicy render = parse_render_policy(a.render);
  if (a.update_baseline && a.baseline.empty())
    throw std::invalid_argument("--update-baseline needs --baseline FILE");
  if (a.jobs < 0) throw std::invalid_argument("--jobs must be >= 0 (0 = all cores)");
  eval::Baseline baseline;
  if (!a.baseline.empty() && (!a.update_baseline || std::filesystem::exists(a.baseline)))
    baseline = eval::read_baseline(a.baseline);
  CaseRunner runner;
  runner.prepare(suite, mine);

  std::filesystem::create_directories(a.out);
  const std::string results_path = a.out + "/results.jsonl";
  // With --resume the cases already in DIR are not run again; a line cut off by a kill is
  // dropped (and its case run again). Without it DIR's results start empty.
  std::map<std::string, nlohmann::json> done;
  if (a.resume) {
    std::size_t cut = 0;
    done = eval::read_results(results_path, &cut);
    if (cut) std::fprintf(stderr, "resume: dropped %zu cut-off line(s)\n", cut);
    std::map<std::string, nlohmann::json> keep;  // only this suite's cases of this shard
    for (const eval::SuiteCase* c : mine)
      if (auto it = done.find(c->id); it != done.end()) keep.insert(*it);
    done.swap(keep);
  }
  {
    std::string lines;
    for (const auto& [id, j] : done) lines += j.dump() + "\n";
    write_file_atomic(results_path, lines);
  }
  std::vector<const eval::SuiteCase*> todo;
  for (const eval::SuiteCase* c : mine)
    if (!done.count(c->id)) todo.push_back(c);
  if (a.resume)
    std::fprintf(stderr, "resume: %zu case(s) done, %zu to run\n", done.size(), todo.size());

  eval::ResultAppender appender(results_path);
  eval::Progress progress(todo.size(), stderr, ::isatty(STDERR_FILENO));
  std::mutex mu;
  std::atomic<std::size_t> next{0};
  std::exception_ptr fatal;  // a results file that cannot be written stops every worker
  auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      {
        std::lock_guard<std::mutex> lock(mu);
        if (fatal) return;
      }
      const eval::SuiteCase& c = *todo[i];
      nlohmann::json j;
      CaseRunner::Outcome o;
      bool ran = false;
      try {
        o = runner.run(c);
        j = o.json;
        ran = true;
      } catch (const std::exception& e) {
        j = {{"status", "Error"}, {"message", e.what()}, {"mode", c.mode}, {"seed", c.seed}};
      }
      const auto base = baseline.find(c.id);
      const std::map<std::string, std::string>* entry =
          base == baseline.end() ? nullptr : &base->second;
      if (entry) {
        nlohmann::json deltas = nlohmann::json::array();
        for (const eval::MetricDelta& d : eval::compare_to_baseline(c, j, *entry))
          deltas.push_back(
              {{"metric", d.metric}, {"value", d.value}, {"baseline", d.baseline}, {"ok", d.ok}});
        j["baseline"] = deltas;
      }
      // While rewriting the baseline its old values are shown, not enforced.
      const eval::CaseVerdict v = eval::check_case(c, j, a.update_baseline ? nullptr : entry);
      j["case"] = c.id;
      j["pass"] = v.pass;
      j["failure"] = v.message;
      if (ran && (render == RenderPolicy::All || (render == RenderPolicy::Failures && !v.pass))) {
        const std::string folder = media_folder(c.id);
        try {
          nlohmann::json media = nlohmann::json::object();
          for (const auto& [kind, file] : runner.render(c, o, a.out + "/report/" + folder))
            media[kind] = folder + "/" + file;
          j["media"] = media;
        } catch (const std::exception& e) {
          j["media_error"] = e.what();  // the verdict stands; the report says why no video
        }
      }
      std::lock_guard<std::mutex> lock(mu);
      try {
        appender.append(j);  // durable before the case counts as done
      } catch (...) {
        fatal = std::current_exception();
        return;
      }
      done[c.id] = j;
      progress.finished(c.id, v.pass, v.message);
    }
  };
  const int jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int w = 0; w < std::min<int>(jobs, static_cast<int>(todo.size())); ++w)
    pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.done();
  if (fatal) std::rethrow_exception(fatal);
  return finish_campaign(suite, mine, done, {a.out, a.baseline, a.update_baseline});
}

}  // namespace

void add_regress_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<RegressArgs>();
  CLI::App* cmd = app.add_subcommand(
      "regress", "Run a regression suite into --out: results.jsonl, junit.xml, report/");
  cmd->add_option("suite", a->suite, "Suite file (YAML)")->required();
  cmd->add_option("--out", a->out, "Folder for everything the run makes")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "Cases run in parallel (0 = all cores)")
      ->capture_default_str();
  cmd->add_option("--baseline", a->baseline, "Baseline file: metrics must stay within tolerance");
  cmd->add_flag("--update-baseline", a->update_baseline,
                "Rewrite --baseline from this run (its old values are shown, not enforced)");
  cmd->add_option("--render", a->render, "Media for the report: failures, all or none")
      ->capture_default_str();
  cmd->add_flag("--resume", a->resume, "Run only the cases missing from --out");
  cmd->add_option("--shard", a->shard, "Run the slice I/N (cases whose index mod N is I)");
  cmd->callback([a, &run] { run = [a] { return run_regress(*a); }; });
}

}  // namespace snav::cli
