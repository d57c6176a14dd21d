// Benchmark outputs: the OMPL benchmark log (read by ompl_benchmark_statistics.py and
// Planner Arena), a box-plot figure like the paper's results figure, and a summary.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/eval/planner_benchmark.h"

namespace snav::eval {

/// The log in OMPL's benchmark format: one "planner" per mode (geometric_<mode>), one run
/// per query, properties time, solved, status, samples, solution length, raw length,
/// optimum, ratio to optimum.
std::string ompl_benchmark_log(const std::vector<BenchRow>& rows, const BenchSettings& settings,
                               const std::string& experiment, const std::string& host,
                               double total_seconds);

/// Per mode: runs, success rate, median and IQR of samples, length and ratio, p95 ratio.
nlohmann::json bench_summary(const std::vector<BenchRow>& rows, const BenchSettings& settings);

/// SVG with two panels of box plots per mode: samples, and path length / optimum.
std::string bench_figure_svg(const std::vector<BenchRow>& rows, const BenchSettings& settings,
                             const std::string& title);

}  // namespace snav::eval
