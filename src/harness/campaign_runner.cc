#include "snav/harness/campaign_runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

#include "snav/eval/case_fingerprint.h"
#include "snav/eval/progress.h"
#include "snav/eval/result_store.h"
#include "snav/eval/trajectory_file.h"
#include "snav/harness/campaign_report.h"
#include "snav/harness/map_summary.h"
#include "snav/os/output_file.h"
#include "snav/sim/robot_profile.h"

namespace snav::harness {

std::vector<std::string> campaign_writes() {
  return {"results.jsonl",  "junit.xml", "report/index.html",
          "report/media/*", "slurm/*",   "summary.json"};
}

std::vector<std::string> suite_inputs(const eval::Suite& suite) {
  std::vector<std::string> in = {suite.file};
  for (const eval::SuiteCase& c : suite.cases)
    for (const std::string& f :
         {c.scene, c.robot, c.robot.empty() ? std::string() : sim::profile_path(c.robot), c.path})
      if (!f.empty() && std::find(in.begin(), in.end(), f) == in.end()) in.push_back(f);
  return in;
}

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

Judge regress_judge(const eval::Baseline& baseline, bool updating) {
  return [&baseline, updating](const eval::SuiteCase& c, eval::CaseResult& r) {
    const auto base = baseline.find(c.id);
    const std::map<std::string, std::string>* entry =
        base == baseline.end() ? nullptr : &base->second;
    r.baseline.reset();
    if (entry) r.baseline = eval::compare_to_baseline(c, r, *entry);
    // While rewriting the baseline its old values are shown, not enforced.
    return eval::check_case(c, r, updating ? nullptr : entry);
  };
}

void record_verdict(const Judge& judge, const eval::SuiteCase& c, eval::CaseResult& result) {
  const eval::CaseVerdict v = judge(c, result);
  result.pass = v.pass;
  result.failure = v.message;
}

bool made_from(const eval::CaseResult& result,
               const std::map<std::string, std::string>& fingerprints, const std::string& id) {
  const auto f = fingerprints.find(id);
  return f != fingerprints.end() && result.fingerprint == f->second;
}

nlohmann::json regress_settings() { return {{"command", "regress"}}; }

std::map<std::string, std::string> fingerprint_cases(
    const std::vector<const eval::SuiteCase*>& cases, const nlohmann::json& settings) {
  eval::CaseFingerprinter fingerprint(
      {{"settings", settings}, {"versions", versions_json()}},
      [](const std::string& urdf) { return std::vector<std::string>{sim::profile_path(urdf)}; });
  std::map<std::string, std::string> out;
  for (const eval::SuiteCase* c : cases) out[c->id] = fingerprint(*c);
  return out;
}

void attach_media(CaseRunner& runner, const eval::SuiteCase& c, const CaseRunner::Outcome& o,
                  const std::string& out, eval::CaseResult& r) {
  const std::string folder = media_folder(c.id);
  try {
    std::map<std::string, std::string> media;
    for (const auto& [kind, file] : runner.render(c, o, out + "/report/" + folder))
      media[kind] = folder + "/" + file;
    r.media = media;
  } catch (const std::exception& e) {
    r.media_error = e.what();  // the verdict stands; the report says why there is no video
  }
}

/// The run's trajectory beside the case's media, as the case asks (csv or tum).
void attach_trajectory(const eval::SuiteCase& c, const CaseRunner::Outcome& o,
                       const std::string& out, eval::CaseResult& r) {
  const eval::TrajectoryFormat format = eval::parse_trajectory_format(c.trajectory);
  const std::string file =
      format == eval::TrajectoryFormat::Csv ? "trajectory.csv" : "trajectory.tum";
  const std::string folder = media_folder(c.id);
  try {
    os::make_folder(out + "/report/" + folder);
    os::write_file_atomic(out + "/report/" + folder + "/" + file,
                          eval::trajectory_text(o.run, format));
    r.media["trajectory"] = folder + "/" + file;
  } catch (const std::exception& e) {
    r.media_error = e.what();
  }
}

std::map<std::string, eval::CaseResult> run_campaign(
    const std::vector<const eval::SuiteCase*>& mine, CaseRunner& runner, const CampaignRun& a,
    const Judge& judge) {
  if (a.jobs < 0) throw std::invalid_argument("--jobs must be >= 0 (0 = all cores)");
  const std::string results_path = a.out + "/results.jsonl";
  const auto fingerprint = [&a](const std::string& id) {
    const auto it = a.fingerprints.find(id);
    return it == a.fingerprints.end() ? std::string() : it->second;
  };
  // With --resume the cases already in DIR are not run again; a line cut off by a kill is
  // dropped (and its case run again). Without it DIR's results start empty. DIR is read and
  // judged before anything in it changes.
  std::map<std::string, eval::CaseResult> done;
  if (a.resume) {
    std::size_t cut = 0;
    std::map<std::string, eval::CaseResult> found = eval::read_results(results_path, &cut);
    if (cut) std::fprintf(stderr, "resume: dropped %zu cut-off line(s)\n", cut);
    std::map<std::string, const eval::SuiteCase*> ids;
    for (const eval::SuiteCase* c : mine) ids[c->id] = c;
    std::vector<std::string> stale;
    for (auto& [id, j] : found) {
      if (!ids.count(id))
        throw std::invalid_argument(
            results_path + ": holds a result of case '" + id +
            "', which this campaign does not have: another suite, shard or run count wrote "
            "this folder (fix: give a new --out, or drop --resume to start it again)");
      if (!made_from(j, a.fingerprints, id)) {
        stale.push_back(id);
        continue;
      }
      // The same run; its verdict is this campaign's (a baseline may have moved since).
      record_verdict(judge, *ids.at(id), j);
      done.emplace(id, std::move(j));
    }
    if (!found.empty() && done.empty())
      throw std::invalid_argument(
          results_path + ": none of its " + std::to_string(found.size()) +
          " result(s) was made from this campaign's inputs (scene, robot, settings, seed or "
          "build differ): another suite wrote this folder (fix: give a new --out, or drop "
          "--resume to start it again)");
    if (!stale.empty()) {
      std::string list;
      for (std::size_t k = 0; k < stale.size() && k < 10; ++k) list += (k ? ", " : "") + stale[k];
      if (stale.size() > 10) list += ", ...";
      std::fprintf(stderr,
                   "resume: %zu result(s) were made from other inputs (scene, robot, settings, "
                   "seed or build): running them again: %s\n",
                   stale.size(), list.c_str());
    }
  }
  os::make_folder(a.out);
  {
    std::string lines;
    for (const auto& [id, r] : done) lines += r.to_json().dump() + "\n";
    os::write_file_atomic(results_path, lines);
  }
  std::vector<const eval::SuiteCase*> todo;
  for (const eval::SuiteCase* c : mine)
    if (!done.count(c->id)) todo.push_back(c);
  if (a.resume)
    std::fprintf(stderr, "resume: %zu case(s) done, %zu to run\n", done.size(), todo.size());

  eval::ResultAppender appender(results_path);
  // Versions, build and host in every line: a line read on its own says what produced it
  // (no clock time here, so that a rerun writes the same file).
  const nlohmann::json provenance = provenance_json();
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
      eval::CaseResult j;
      CaseRunner::Outcome o;
      bool ran = false;
      try {
        o = runner.run(c);
        j = o.result;
        ran = true;
      } catch (const std::exception& e) {
        j.status.reset();  // "Error"
        j.message = e.what();
        j.mode = planner::to_string(c.mode);
        j.figures = {{"seed", c.seed}};
      }
      record_verdict(judge, c, j);
      const bool pass = j.pass;
      j.case_id = c.id;
      j.fingerprint = fingerprint(c.id);
      j.provenance = provenance;
      if (ran && (a.render == RenderPolicy::All || (a.render == RenderPolicy::Failures && !pass)))
        attach_media(runner, c, o, a.out, j);
      if (ran && !c.trajectory.empty()) attach_trajectory(c, o, a.out, j);
      std::lock_guard<std::mutex> lock(mu);
      try {
        appender.append(j);  // durable before the case counts as done
      } catch (...) {
        fatal = std::current_exception();
        return;
      }
      done[c.id] = j;
      progress.finished(c.id, pass, j.failure);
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
  return done;
}

}  // namespace snav::harness
