// The jobs behind `snav map`, `snav plan` and `snav bench` as library calls: the CLI prints
// the documents they make and the Python module returns them, so both give the same JSON.
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "snav/eval/bench_report.h"
#include "snav/eval/planner_benchmark.h"
#include "snav/harness/campaign_report.h"
#include "snav/harness/case_runner.h"
#include "snav/planner/plan.h"
#include "snav/planner/planner_settings.h"

namespace snav::harness {

/// What `snav map --json` prints: the map summary, the loader's warnings and the timings.
nlohmann::json map_document(const LoadedMap& lm);

/// One query of `snav plan`.
struct PlanJob {
  std::string from, to;                  // x,y, a room id or a room name
  planner::PlannerSettings settings;     // validated by the planner
  std::vector<sgraph::Id> block, avoid;  // doorways and rooms cut from the semantic graph
  bool optimum = true;  // also compute the exact optimum (shortest path for the disc)
};

struct PlanJobResult {
  planner::Plan plan;
  std::optional<double> optimum;
  std::vector<map::Point> optimum_path;
};

/// Plans `job` on `map`. Throws std::invalid_argument for an endpoint in an avoided room
/// or bad settings, sgraph::SceneError for endpoints that are not in the map.
PlanJobResult run_plan_job(const map::GlobalMap& map, const PlanJob& job);

/// What `snav plan --json` prints for `result` of `job` on the scene file `scene`.
nlohmann::json plan_document(const map::GlobalMap& map, const PlanJob& job,
                             const PlanJobResult& result, const std::string& scene);

/// A benchmark of `snav bench`: every mode on the same random queries.
struct BenchJob {
  eval::BenchSettings bench;
  /// Folder for runs.jsonl, ompl_benchmark.log, results.svg and summary.json ("" = none).
  std::string out;
};

struct BenchJobResult {
  std::vector<eval::ModeSummary> modes;
  nlohmann::json summary;  // what `snav bench --json` prints (and summary.json holds)
};

/// Runs done of total, failed so far: called after every run.
using BenchProgress =
    std::function<void(std::size_t done, std::size_t total, std::size_t failed, double elapsed_s)>;

/// Runs `job` on the scene `source` loaded as `lm`; `on_progress` (optional) sees every run.
/// Throws std::invalid_argument for bad settings, os::OutputError when `out` cannot be written.
BenchJobResult run_bench_job(const SceneSource& source, const LoadedMap& lm, const BenchJob& job,
                             const BenchProgress& on_progress = {});

/// One case of `snav run`: its outcome, and its result as `snav run --json` prints it (case
/// "run", passed when it reached the goal, with provenance).
struct RunJobResult {
  CaseRunner::Outcome outcome;
  eval::CaseResult result;
};

/// Checks `spec` against its scene (door events naming doorways it has, endpoints, settings),
/// then plans and drives it. Throws std::invalid_argument or sgraph::SceneError on refusal.
RunJobResult run_case_job(CaseRunner& runner, const CaseSpec& spec,
                          const ObserverFactory& observe = {});

/// A suite run here, as `snav regress SUITE` runs it without Slurm.
struct RegressJob {
  std::string suite, out = "out/regress", shard, baseline;
  std::string render = "failures";  // failures, all or none
  int jobs = 0;                     // 0: all cores
  bool resume = false, update_baseline = false;
};

struct RegressJobResult {
  CampaignTally tally;
  nlohmann::json document;  // what `snav regress --json` prints (campaign_document)
};

/// Refuses bad input before `job.out` is touched, runs the cases, writes the campaign's files.
RegressJobResult run_regress_job(const RegressJob& job);
/// Only the refusals of run_regress_job (a campaign sent elsewhere checks here first); the
/// suite loaded.
eval::Suite check_regress_job(const RegressJob& job);

}  // namespace snav::harness
