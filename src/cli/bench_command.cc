#include "cli/bench_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "snav/build_info.h"
#include "cli/exit_codes.h"
#include "snav/harness/map_summary.h"
#include "snav/os/output_file.h"
#include "snav/harness/plan_report.h"
#include "cli/planner_options.h"
#include "cli/scene_options.h"
#include "snav/eval/bench_report.h"
#include "snav/eval/case_result.h"
#include "snav/eval/planner_benchmark.h"

namespace snav::cli {
namespace {

struct BenchArgs {
  SceneOptions scene;
  PlannerOptions planner;
  eval::BenchSettings bench;
  std::string modes = "irrt,sgraphs,sps";
  std::string out = "out/bench";
  bool json = false;
};

std::vector<planner::Mode> parse_modes(const std::string& list) {
  std::vector<planner::Mode> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(planner::parse_mode(item));
  return out;
}

nlohmann::json row_json(const eval::BenchQuery& q, const eval::BenchRow& r,
                        const eval::BenchSettings& s) {
  nlohmann::json j = {{"query", r.query},
                      {"mode", planner::to_string(r.mode)},
                      {"status", planner::to_string(r.status)},
                      {"samples", r.samples},
                      {"seconds", r.seconds},
                      {"start", {q.start.x(), q.start.y()}},
                      {"goal", {q.goal.x(), q.goal.y()}},
                      {"start_room", q.start_room},
                      {"goal_room", q.goal_room},
                      {"route_rooms", r.route_rooms},
                      {"seed", s.seed},
                      {"planner", s.planner.planner},
                      {"time_budget_s", s.planner.time_budget},
                      {"snav_version", kVersion}};
  if (r.success()) {
    j["length_m"] = r.length;
    j["raw_length_m"] = r.raw_length;
    j["path"] = harness::points_json(r.path);
  }
  if (r.optimum) {
    j["optimum_m"] = *r.optimum;
    j["optimum_path"] = harness::points_json(q.optimum_path);
  }
  if (r.success() && r.optimum) j["ratio_to_optimum"] = r.ratio();
  return j;
}

int run_bench(BenchArgs& a) {
  a.bench.planner = a.planner.resolve();
  a.bench.modes = parse_modes(a.modes);
  a.bench.validate();
  LoadedMap lm = load_scene_map(a.scene);
  os::make_folder(a.out);
  std::cerr << "bench: making " << a.bench.queries << " queries (with their exact optima)...\n";
  const std::vector<eval::BenchQuery> queries = eval::make_queries(lm.map, a.bench);

  const std::string rows_path = a.out + "/runs.jsonl";
  std::ofstream rows_file(rows_path, std::ios::trunc);
  if (!rows_file)
    throw os::OutputError(rows_path + ": cannot be written (fix: give --out a folder you can write)");
  const std::size_t total = queries.size() * a.bench.modes.size();
  std::size_t done = 0, failed = 0;
  const bool tty = isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  auto on_row = [&](const eval::BenchQuery& q, const eval::BenchRow& r) {
    rows_file << row_json(q, r, a.bench).dump() << "\n";
    rows_file.flush();  // a killed benchmark keeps every finished run
    if (!rows_file) throw os::OutputError(rows_path + ": write failed (fix: free disk space)");
    ++done;
    failed += !r.success();
    if (tty || done % std::max<std::size_t>(1, total / 20) == 0 || done == total) {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "%s[%6zu/%zu] %zu failed, %.0f s elapsed, %.0f s left%s",
                   tty ? "\r" : "", done, total, failed, el, el / done * (total - done),
                   tty ? "  " : "\n");
    }
  };
  const std::vector<eval::BenchRow> rows = eval::run_benchmark(lm.map, a.bench, queries, on_row);
  if (tty) std::fprintf(stderr, "\n");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  os::write_file_atomic(
      a.out + "/ompl_benchmark.log",
      eval::ompl_benchmark_log(rows, a.bench, std::filesystem::path(a.scene.scene).stem().string(),
                               host, seconds));
  char title[256];
  std::snprintf(title, sizeof title, "%s: %d queries, %.3g s budget, %s", a.scene.scene.c_str(),
                a.bench.queries, a.bench.planner.time_budget, a.bench.planner.planner.c_str());
  os::write_file_atomic(a.out + "/results.svg", eval::bench_figure_svg(rows, a.bench, title));
  const std::vector<eval::ModeSummary> modes = eval::bench_summary(rows, a.bench);
  const nlohmann::json summary = {{"schema_version", eval::kCaseResultSchema},
                                  {"scene", a.scene.scene},
                            {"queries", a.bench.queries},
                            {"seed", a.bench.seed},
                            {"settings", harness::settings_json(a.bench.planner)},
                            {"modes", eval::bench_summary_json(modes)},
                            {"seconds", seconds},
                            {"provenance", harness::provenance_json()}};
  os::write_file_atomic(a.out + "/summary.json", summary.dump(2) + "\n");
  if (a.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::printf("%-8s %7s %10s %18s %10s %20s %8s %8s\n", "mode", "success", "samples", "(IQR)",
                "length", "(IQR)", "ratio", "p95");
    for (const eval::ModeSummary& m : modes)
      std::printf("%-8s %6.1f%% %10.0f %8.0f..%-8.0f %10.3f %9.3f..%-9.3f %8.4f %8.4f\n",
                  planner::to_string(m.mode), 100.0 * m.success_rate, m.samples.median,
                  m.samples.q1, m.samples.q3, m.length_m.median, m.length_m.q1, m.length_m.q3,
                  m.ratio_to_optimum.median, m.ratio_to_optimum.p95);
    std::printf("wrote %s/{runs.jsonl, ompl_benchmark.log, results.svg, summary.json}\n",
                a.out.c_str());
  }
  return kExitDone;
}

}  // namespace

void add_bench_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd =
      app.add_subcommand("bench", "The paper's evaluation: every mode on the same random queries");
  add_scene_options(*cmd, a->scene);
  add_planner_options(*cmd, a->planner, false);
  cmd->add_option("--queries", a->bench.queries, "Random start/goal pairs in different rooms")
      ->capture_default_str();
  cmd->add_option("--modes", a->modes, "Comma-separated modes")->capture_default_str();
  cmd->add_option("--query-seed", a->bench.seed, "Seed of the random queries")
      ->capture_default_str();
  cmd->add_option("--out", a->out,
                  "Folder for runs.jsonl, ompl_benchmark.log, results.svg, summary.json")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->callback([a, &run] { run = [a] { return run_bench(*a); }; });
}

}  // namespace snav::cli
