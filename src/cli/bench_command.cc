#include "cli/bench_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/exit_codes.h"
#include "cli/planner_options.h"
#include "cli/scene_options.h"
#include "snav/eval/bench_report.h"
#include "snav/eval/planner_benchmark.h"
#include "snav/harness/jobs.h"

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

int run_bench(BenchArgs& a) {
  a.bench.planner = a.planner.resolve();
  a.bench.modes = parse_modes(a.modes);
  a.bench.validate();
  LoadedMap lm = load_scene_map(a.scene);
  std::cerr << "bench: making " << a.bench.queries << " queries (with their exact optima)...\n";
  const bool tty = isatty(STDERR_FILENO);
  auto progress = [tty](std::size_t done, std::size_t total, std::size_t failed, double el) {
    if (tty || done % std::max<std::size_t>(1, total / 20) == 0 || done == total)
      std::fprintf(stderr, "%s[%6zu/%zu] %zu failed, %.0f s elapsed, %.0f s left%s",
                   tty ? "\r" : "", done, total, failed, el, el / done * (total - done),
                   tty ? "  " : "\n");
  };
  const harness::BenchJobResult result =
      harness::run_bench_job(a.scene, lm, {a.bench, a.out}, progress);
  if (tty) std::fprintf(stderr, "\n");
  const std::vector<eval::ModeSummary>& modes = result.modes;
  const nlohmann::json& summary = result.summary;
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
