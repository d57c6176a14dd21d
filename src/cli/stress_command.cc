#include "cli/stress_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include "snav/build_info.h"
#include "cli/campaign_report.h"
#include "cli/campaign_runner.h"
#include "cli/case_runner.h"
#include "cli/exit_codes.h"
#include "cli/output_file.h"
#include "cli/run_report.h"
#include "cli/slurm_campaign.h"
#include "snav/eval/planner_benchmark.h"
#include "snav/eval/result_store.h"
#include "snav/eval/stress_summary.h"
#include "snav/semantic/endpoint.h"
#include "snav/semantic/semantic_graph.h"
#include "snav/sgraph/scene_loader.h"

namespace snav::cli {
namespace {

struct StressArgs {
  std::string scene, out = "out/stress", robot = std::string(kSourceDir) + "/models/diffbot.urdf";
  std::string mode = "sps", shard;
  int runs = 100, closures = 1, jobs = 0, worst = 3;
  long iterations = 1500;
  std::uint32_t seed = 1;
  double near_min = 1.5, near_max = 3.0, max_time = 180;
  double rate = 0, reopen_after = 0;  // closures at random times (per simulated second)
  double replan_effort = nav::NavigatorSettings{}.replan_effort;
  bool resume = false;
  bool slurm = false;
  SlurmOptions slurm_options;
  std::string merge_dir;  // --merge-shards: join DIR/<i> folders instead of running
};

/// The campaign as a suite: run k is a random pair (from the seed) whose first `closures`
/// doorways on its route, then others at random, close when the robot comes within a random
/// distance of them. Every shard and every resume makes the same cases.
eval::Suite stress_suite(const StressArgs& a, const map::GlobalMap& m) {
  eval::Suite s;
  s.name = "stress-" + std::filesystem::path(a.scene).stem().string();
  s.file = a.scene;
  const std::vector<eval::RandomPair> pairs = eval::random_pairs(m, a.runs, a.seed, 0.45);
  const semantic::SemanticGraph graph(m);
  std::vector<sgraph::Id> all_doors;
  for (const map::DoorwayPassage& d : m.doorways()) all_doors.push_back(d.id);
  for (int k = 0; k < a.runs; ++k) {
    std::mt19937 rng(a.seed * 7919u + static_cast<std::uint32_t>(k));
    const eval::RandomPair& p = pairs[k];
    eval::SuiteCase c;
    char id[32];
    std::snprintf(id, sizeof id, "run-%05d", k);
    c.id = id;
    c.scene = a.scene;
    c.robot = a.robot;
    c.from = semantic::format_point(p.start);
    c.to = semantic::format_point(p.goal);
    c.mode = a.mode;
    c.iterations = a.iterations;
    c.seed = a.seed * 1000003u + static_cast<std::uint32_t>(k);
    c.max_time = a.max_time;
    c.tolerances.clear();
    std::vector<sgraph::Id> route =
        graph.search(p.start_room, p.start, p.goal_room, p.goal).doorways;
    std::shuffle(route.begin(), route.end(), rng);
    std::vector<sgraph::Id> others;
    for (sgraph::Id d : all_doors)
      if (std::find(route.begin(), route.end(), d) == route.end()) others.push_back(d);
    std::shuffle(others.begin(), others.end(), rng);
    route.insert(route.end(), others.begin(), others.end());
    std::uniform_real_distribution<double> near(a.near_min, a.near_max);
    std::exponential_distribution<double> gap(a.rate > 0 ? a.rate : 1.0);
    double t = 0;
    for (int j = 0; j < std::min<int>(a.closures, static_cast<int>(route.size())); ++j) {
      if (a.rate > 0) {
        // A Poisson process of closures; each door may reopen a fixed time later.
        t += gap(rng);
        c.doors.push_back({route[j], t, true, 0.0});
        if (a.reopen_after > 0) c.doors.push_back({route[j], t + a.reopen_after, false, 0.0});
      } else {
        c.doors.push_back({route[j], 0.0, true, near(rng)});
      }
    }
    s.cases.push_back(c);
  }
  return s;
}

std::string num(double v, const char* f = "%.3f") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string stats_text(const nlohmann::json& s, double scale = 1, const char* unit = "") {
  if (s.value("n", 0) == 0) return "none";
  return "median " + num(s["median"].get<double>() * scale) + unit + ", p95 " +
         num(s["p95"].get<double>() * scale) + unit + ", max " +
         num(s["max"].get<double>() * scale) + unit + " (n = " + std::to_string(s["n"].get<int>()) +
         ")";
}

/// The results of the shard folders DIR/<i> (a Slurm stress campaign's), by case id; a case
/// in two folders means the shards overlap, which is refused, as is one made from other
/// inputs (its fingerprint differs).
std::map<std::string, nlohmann::json> read_shards(
    const eval::Suite& suite, const std::string& dir,
    const std::map<std::string, std::string>& fingerprints) {
  std::set<std::string> ids;
  for (const eval::SuiteCase& c : suite.cases) ids.insert(c.id);
  std::map<std::string, nlohmann::json> done;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string file = entry.path().string() + "/results.jsonl";
    for (auto& [id, j] : eval::read_results(file)) {
      if (!ids.count(id))
        throw std::invalid_argument(file + ": run '" + id + "' is not one of this campaign's " +
                                    "(fix: merge the shards of one stress campaign)");
      if (!made_from(j, fingerprints, id))
        throw std::invalid_argument(file + ": run '" + id +
                                    "' was made from other inputs than this campaign's (its "
                                    "arguments, scene, robot or build differ) (fix: merge with "
                                    "the arguments the shards ran with, or run the shard again)");
      if (!done.emplace(id, std::move(j)).second)
        throw std::invalid_argument(file + ": run '" + id + "' is in two shard folders");
    }
  }
  return done;
}

/// `--slurm`: the same arguments travel to every shard; the merge renders the worst runs.
int submit_stress(const StressArgs& a, const eval::Suite& suite) {
  if (!a.shard.empty() || a.resume || !a.merge_dir.empty())
    throw std::invalid_argument(
        "--slurm makes its own shards and resumes them: drop --shard "
        "and --resume");
  auto abs = [](const std::string& p) {
    return std::filesystem::absolute(p).lexically_normal().string();
  };
  auto exact = [](double v) {  // every digit, so each task draws the same runs
    std::ostringstream o;
    o.precision(17);
    o << v;
    return o.str();
  };
  const std::vector<std::string> common = {"stress",          abs(a.scene),
                                           "--runs",          std::to_string(a.runs),
                                           "--closures",      std::to_string(a.closures),
                                           "--seed",          std::to_string(a.seed),
                                           "--robot",         abs(a.robot),
                                           "--mode",          a.mode,
                                           "--iterations",    std::to_string(a.iterations),
                                           "--near",          exact(a.near_min),
                                           "--near-max",      exact(a.near_max),
                                           "--rate",          exact(a.rate),
                                           "--reopen-after",  exact(a.reopen_after),
                                           "--max-time",      exact(a.max_time),
                                           "--replan-effort", exact(a.replan_effort)};
  CampaignSpec spec;
  spec.kind = "stress";
  spec.name = suite.name;
  spec.out = a.out;
  spec.jobs = a.jobs;
  spec.task_args = common;
  spec.task_args.insert(spec.task_args.end(), {"--render-worst", "0"});
  spec.merge_args = common;
  spec.merge_args.insert(spec.merge_args.end(), {"--render-worst", std::to_string(a.worst)});
  return submit_slurm_campaign(spec, a.slurm_options);
}

int run_stress(const StressArgs& a) {
  if (a.runs < 1 || a.runs > 10000000) throw std::invalid_argument("--runs must be in [1, 1e7]");
  if (a.closures < 0) throw std::invalid_argument("--closures must be >= 0");
  if (a.iterations < 1) throw std::invalid_argument("--iterations must be >= 1");
  if (a.worst < 0) throw std::invalid_argument("--render-worst must be >= 0");
  if (!(a.rate >= 0 && a.rate <= 100) || !(a.reopen_after >= 0))
    throw std::invalid_argument("--rate must be in [0, 100] per s and --reopen-after >= 0 s");
  if (a.reopen_after > 0 && a.rate == 0)
    throw std::invalid_argument("--reopen-after needs --rate (closures at known times)");
  if (!(a.near_min > 0 && a.near_min <= a.near_max))
    throw std::invalid_argument("--near MIN MAX: give 0 < MIN <= MAX metres");
  // Replanning mends the route's subproblems: irrt has neither a route nor subproblems.
  if (planner::parse_mode(a.mode) == planner::Mode::Irrt)
    throw std::invalid_argument(
        "--mode irrt: cannot replan when a door closes (fix: use sps or sgraphs)");
  const map::GlobalMap m = map::GlobalMap::build(sgraph::load_scene(a.scene).scene);
  const eval::Suite suite = stress_suite(a, m);
  const std::vector<const eval::SuiteCase*> mine = shard_cases(suite, a.shard);
  nav::NavigatorSettings nav;
  nav.measure_scratch = true;  // every replan is timed against a fresh plan of the same query
  nav.replan_effort = a.replan_effort;
  nav.validate();
  CaseRunner runner(nav);
  runner.prepare(suite, mine);
  if (a.slurm) return submit_stress(a, suite);
  const Judge judge = [](const eval::SuiteCase&, nlohmann::json& j) {
    return eval::stress_verdict(j);
  };
  CampaignRun campaign{a.out, a.jobs, a.resume, RenderPolicy::None, {}};
  // The navigator's settings are the campaign's own; the rest is in each case.
  campaign.fingerprints = fingerprint_cases(mine, {{"command", "stress"},
                                                   {"replan_effort", nav.replan_effort},
                                                   {"measure_scratch", nav.measure_scratch}});
  std::map<std::string, nlohmann::json> done =
      a.merge_dir.empty() ? run_campaign(mine, runner, campaign, judge)
                          : read_shards(suite, a.merge_dir, campaign.fingerprints);

  // The worst runs as videos: failures first, then the longest detours.
  std::vector<const eval::SuiteCase*> ranked;
  for (const eval::SuiteCase* c : mine)
    if (done.count(c->id)) ranked.push_back(c);
  auto badness = [&](const eval::SuiteCase* c) {
    const nlohmann::json& j = done.at(c->id);
    const nlohmann::json* d = eval::metric_at(j, "detour.ratio");
    return std::pair<int, double>(j.value("pass", false) ? 0 : 1,
                                  d && d->is_number() ? d->get<double>() : 0.0);
  };
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](auto* x, auto* y) { return badness(x) > badness(y); });
  for (int k = 0; k < std::min<int>(a.worst, static_cast<int>(ranked.size())); ++k) {
    const eval::SuiteCase& c = *ranked[k];
    if (done[c.id].contains("media")) continue;  // rendered by an earlier, resumed run
    std::fprintf(stderr, "rendering worst case %d: %s\n", k + 1, c.id.c_str());
    const CaseRunner::Outcome o = runner.run(c);
    if (undrivable(o.plan)) continue;
    attach_media(runner, c, o, a.out, done[c.id]);
  }

  std::vector<nlohmann::json> ordered;
  for (const eval::SuiteCase* c : mine)
    if (auto it = done.find(c->id); it != done.end()) ordered.push_back(it->second);
  const nlohmann::json s = eval::stress_summary(ordered);
  nlohmann::json doc = {{"scene", a.scene},
                        {"runs", a.runs},
                        {"closures", a.closures},
                        {"seed", a.seed},
                        {"mode", a.mode},
                        {"iterations", a.iterations},
                        {"near_m", {a.near_min, a.near_max}},
                        {"rate_per_s", a.rate},
                        {"reopen_after_s", a.reopen_after},
                        {"shard", a.shard},
                        {"summary", s}};
  write_file_atomic(a.out + "/summary.json", doc.dump(2) + "\n");
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"runs", std::to_string(s["runs"].get<int>())},
      {"success where a route existed",
       num(100 * s["success_when_route_existed"].get<double>(), "%.1f") + "% of " +
           std::to_string(s["route_existed"].get<int>())},
      {"NoRoute declared where none existed", std::to_string(s["no_route_declared"].get<int>()) +
                                                  " of " +
                                                  std::to_string(s["no_route_runs"].get<int>())},
      {"NoRoute declared wrongly", std::to_string(s["no_route_declared_wrongly"].get<int>())},
      {"detection latency", stats_text(s["detection_latency_s"], 1, " s")},
      {"replan time", stats_text(s["replan_s"], 1000, " ms")},
      {"from-scratch plan time", stats_text(s["replan_from_scratch_s"], 1000, " ms")},
      {"replan / from scratch", stats_text(s["replan_over_scratch"])},
      {"replan length / from-scratch length", stats_text(s["replan_length_over_scratch"])},
      {"subproblems solved / reused", std::to_string(s["subproblems_solved"].get<int>()) + " / " +
                                          std::to_string(s["subproblems_reused"].get<int>())},
      {"detour ratio", stats_text(s["detour_ratio"])},
      {"contacts", std::to_string(s["contacts"].get<int>())},
      {"crashes", std::to_string(s["crashes"].get<int>())},
      {"false detections", std::to_string(s["false_detections"].get<int>())}};
  for (const auto& [k, v] : rows) std::printf("%-38s %s\n", k.c_str(), v.c_str());
  CampaignOutput out{a.out, "", false, rows};
  return finish_campaign(suite, mine, done, out);
}

}  // namespace

void add_stress_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<StressArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stress", "Random queries with random door closures: detection, replanning, NoRoute");
  cmd->add_option("scene", a->scene, "Scene file")->required();
  cmd->add_option("--runs", a->runs, "Random runs")->capture_default_str();
  cmd->add_option("--closures", a->closures,
                  "Doors closed per run (on its route first), each as the robot comes near")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the queries and closures")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "Runs in parallel (0 = all cores)")->capture_default_str();
  cmd->add_option("--out", a->out, "Folder: results.jsonl, summary.json, junit.xml, report/")
      ->capture_default_str();
  cmd->add_option("--robot", a->robot, "URDF of a differential-drive robot")->capture_default_str();
  cmd->add_option("--mode", a->mode, "sgraphs or sps (irrt cannot replan)")->capture_default_str();
  cmd->add_option("--iterations", a->iterations, "Planner iterations per (sub)problem")
      ->capture_default_str();
  cmd->add_option("--near", a->near_min, "A door closes when the robot is this near, min m")
      ->capture_default_str();
  cmd->add_option("--near-max", a->near_max, "... max m")->capture_default_str();
  cmd->add_option("--rate", a->rate,
                  "Close the doors at random times instead, a Poisson process of this rate (1/s)")
      ->capture_default_str();
  cmd->add_option("--reopen-after", a->reopen_after, "With --rate: each door reopens S s later")
      ->capture_default_str();
  cmd->add_option("--max-time", a->max_time, "Simulated seconds per run")->capture_default_str();
  cmd->add_option("--replan-effort", a->replan_effort,
                  "A replan's share of the planner's iterations, in (0, 1]")
      ->capture_default_str();
  cmd->add_option("--render-worst", a->worst, "Videos of the K worst runs")->capture_default_str();
  cmd->add_flag("--resume", a->resume, "Run only the runs missing from --out");
  cmd->add_option("--shard", a->shard, "Run the slice I/N");
  cmd->add_flag("--slurm", a->slurm,
                "Submit to Slurm as a job array of --shards tasks and a finish job (as "
                "`snav regress --slurm`); follow it with `snav regress --status DIR`");
  add_slurm_options(*cmd, a->slurm_options);
  cmd->add_option("--merge-shards", a->merge_dir,
                  "Internal: join the shard folders DIR/<i> into --out (the finish job)")
      ->group("");
  cmd->callback([a, &run] { run = [a] { return run_stress(*a); }; });
}

}  // namespace snav::cli
