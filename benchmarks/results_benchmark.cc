// What results out and paths in cost: reading another planner's path of N waypoints in each
// format, and a run's metrics and trajectory file over a 120 s run at 50 Hz (6,000 steps).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "snav/eval/run_metrics.h"
#include "snav/eval/trajectory_file.h"
#include "snav/planner/path_file.h"

namespace {

using namespace snav;

// A wavy path of n waypoints 1 cm apart, as each format writes it.
std::string path_text(int n, const std::string& format) {
  std::string s = format == "csv" ? "x,y\n" : format == "json" ? "[" : "header:\n  frame_id: map\nposes:\n";
  char b[256];
  for (int k = 0; k < n; ++k) {
    const double x = 0.01 * k, y = 3 + 0.5 * std::sin(0.01 * k);
    if (format == "csv")
      std::snprintf(b, sizeof b, "%.6f,%.6f\n", x, y);
    else if (format == "json")
      std::snprintf(b, sizeof b, "%s[%.6f, %.6f]", k ? ", " : "", x, y);
    else
      std::snprintf(b, sizeof b,
                    "- header:\n    frame_id: map\n  pose:\n    position:\n      x: %.6f\n      y: %.6f\n"
                    "      z: 0.0\n    orientation:\n      x: 0.0\n      y: 0.0\n      z: 0.0\n      w: 1.0\n",
                    x, y);
    s += b;
  }
  if (format == "json") s += "]\n";
  return s;
}

void path_file(benchmark::State& state, const std::string& format) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = path_text(n, format);
  for (auto _ : state) benchmark::DoNotOptimize(planner::parse_path_file(text, "bench").points.size());
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["bytes"] = static_cast<double>(text.size());
}
void BM_PathFileCsv(benchmark::State& s) { path_file(s, "csv"); }
void BM_PathFileJson(benchmark::State& s) { path_file(s, "json"); }
void BM_PathFileNav2Echo(benchmark::State& s) { path_file(s, "nav2"); }
BENCHMARK(BM_PathFileCsv)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathFileJson)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathFileNav2Echo)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

sim::RunResult run_of(int steps) {
  sim::RunResult r;
  r.status = sim::RunStatus::Success;
  r.top_speed = 0.5;
  for (int k = 0; k < steps; ++k) {
    const double t = 0.02 * (k + 1);
    r.trajectory.push_back({0.4 * t, 3 + 0.2 * std::sin(t), 0.1 * std::cos(t)});
    r.states.push_back({t, 0.4 + 0.003 * std::sin(37.0 * k), 0.1 * std::cos(t), 0.2 + 0.1 * std::sin(t)});
  }
  r.time_to_goal = r.sim_time = 0.02 * steps;
  r.driven_length = 0.4 * r.sim_time;
  return r;
}

void BM_RunMetrics(benchmark::State& state) {
  const sim::RunResult r = run_of(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(eval::run_metrics(r, 20.0).linear_jerk_rms);
}
BENCHMARK(BM_RunMetrics)->Arg(6000)->Unit(benchmark::kMicrosecond);

void BM_TrajectoryCsv(benchmark::State& state) {
  const sim::RunResult r = run_of(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(eval::trajectory_text(r, eval::TrajectoryFormat::Csv).size());
}
BENCHMARK(BM_TrajectoryCsv)->Arg(6000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
