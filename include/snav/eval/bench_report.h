// Benchmark outputs: the OMPL benchmark log (read by ompl_benchmark_statistics.py and
// Planner Arena), a box-plot figure like the paper's results figure, and a summary.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/eval/planner_benchmark.h"

namespace snav::eval {

/// The machine a benchmark ran on and when it began, as OMPL's log records them; given to
/// the log rather than read by it, so that a test can fix them.
struct BenchMachine {
  std::string host = "UNKNOWN";
  std::string start;  // local time, "%F %T" as OMPL writes it (e.g. 2024-05-01 14:03:59)
  std::string cpu_model = "unknown";
  unsigned cpu_cores = 0;
  long long memory_mb = 0;  // total physical memory
};

/// This machine now: its host name, the local time, /proc/cpuinfo's model name, the
/// hardware threads and the total memory.
BenchMachine this_machine();

/// The log in OMPL 1.5's benchmark format (Benchmark::saveResultsToStream), read by
/// ompl_benchmark_statistics and Planner Arena: the machine, one "planner" per mode
/// (geometric_<mode>), one run per query with properties time, solved, status, samples,
/// solution length, raw length, optimum, ratio to optimum, and per run the progress
/// properties best cost, iterations and time (the plan's progress samples).
std::string ompl_benchmark_log(const std::vector<BenchRow>& rows, const BenchSettings& settings,
                               const std::string& experiment, const BenchMachine& machine,
                               double total_seconds);

/// Quartiles, 95th percentile and maximum of a column.
struct Quartiles {
  double median = 0, q1 = 0, q3 = 0, p95 = 0, max = 0;
  nlohmann::json to_json() const;
};

/// One mode's figures: runs, success rate, NoRoute answers, and samples, length, ratio to
/// the optimum and seconds.
struct ModeSummary {
  planner::Mode mode = planner::Mode::Sps;
  std::size_t runs = 0, no_route = 0;
  double success_rate = 0;
  Quartiles samples, length_m, ratio_to_optimum, seconds;
  nlohmann::json to_json() const;
};

/// Per mode, in the settings' order.
std::vector<ModeSummary> bench_summary(const std::vector<BenchRow>& rows,
                                       const BenchSettings& settings);

/// The summaries keyed by mode name, as summary.json holds them.
nlohmann::json bench_summary_json(const std::vector<ModeSummary>& modes);

/// SVG with two panels of box plots per mode: samples, and path length / optimum.
std::string bench_figure_svg(const std::vector<BenchRow>& rows, const BenchSettings& settings,
                             const std::string& title);

}  // namespace snav::eval
