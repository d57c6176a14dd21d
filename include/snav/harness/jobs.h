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

}  // namespace snav::harness
