#include "snav/harness/stress_campaign.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include "snav/eval/planner_benchmark.h"
#include "snav/eval/result_store.h"
#include "snav/eval/stress_summary.h"
#include "snav/harness/campaign_merge.h"
#include "snav/harness/campaign_runner.h"
#include "snav/harness/case_runner.h"
#include "snav/harness/run_report.h"
#include "snav/os/output_file.h"
#include "snav/planner/planner_settings.h"
#include "snav/semantic/endpoint.h"
#include "snav/semantic/semantic_graph.h"
#include "snav/sgraph/scene_loader.h"

namespace snav::harness {

eval::Suite stress_suite(const StressSpec& a, const map::GlobalMap& m) {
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
    c.mode = planner::parse_mode(a.mode);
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

namespace {

std::string num(double v, const char* f = "%.3f") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string stats_text(const eval::SampleStats& s, double scale = 1, const char* unit = "") {
  if (s.n == 0) return "none";
  return "median " + num(s.median * scale) + unit + ", p95 " + num(s.p95 * scale) + unit +
         ", max " + num(s.max * scale) + unit + " (n = " + std::to_string(s.n) + ")";
}

}  // namespace

void StressSpec::validate() const {
  const StressSpec& a = *this;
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
}

StressCampaign::StressCampaign(StressSpec spec) : spec_(std::move(spec)) {
  spec_.validate();
  const map::GlobalMap m = map::GlobalMap::build(sgraph::load_scene(spec_.scene).scene);
  suite_ = stress_suite(spec_, m);
  mine_ = shard_cases(suite_, spec_.shard);
  nav_.measure_scratch = true;  // every replan is timed against a fresh plan of the same query
  nav_.replan_effort = spec_.replan_effort;
  nav_.validate();
  runner_ = std::make_unique<CaseRunner>(nav_);
  runner_->prepare(suite_, mine_);
}

StressCampaign::~StressCampaign() = default;

int StressCampaign::submit(const SlurmOptions& options) {
  const StressSpec& a = spec_;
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
  spec.name = suite_.name;
  spec.out = a.out;
  spec.jobs = a.jobs;
  spec.task_args = common;
  spec.task_args.insert(spec.task_args.end(), {"--render-worst", "0"});
  spec.merge_args = common;
  spec.merge_args.insert(spec.merge_args.end(), {"--render-worst", std::to_string(a.worst)});
  return submit_slurm_campaign(spec, options);
}

StressReport StressCampaign::run() {
  const StressSpec& a = spec_;
  const Judge judge = [](const eval::SuiteCase&, eval::CaseResult& r) {
    return eval::stress_verdict(r);
  };
  os::check_outputs({suite_inputs(suite_), {}, {{a.out, campaign_writes()}}});
  CampaignRun campaign{a.out, a.jobs, a.resume, RenderPolicy::None, {}};
  // The navigator's settings are the campaign's own; the rest is in each case.
  campaign.fingerprints = fingerprint_cases(mine_, {{"command", "stress"},
                                                    {"replan_effort", nav_.replan_effort},
                                                    {"measure_scratch", nav_.measure_scratch}});
  std::map<std::string, eval::CaseResult> done;
  if (a.merge_dir.empty()) {
    done = run_campaign(mine_, *runner_, campaign, judge);
  } else {
    std::vector<std::string> dirs;
    for (const auto& entry : std::filesystem::directory_iterator(a.merge_dir))
      dirs.push_back(entry.path().string());
    std::sort(dirs.begin(), dirs.end());
    done = read_shard_results(mine_, dirs, campaign.fingerprints, suite_.name).results;
  }

  // The worst runs as videos: failures first, then the longest detours.
  std::vector<const eval::SuiteCase*> ranked;
  for (const eval::SuiteCase* c : mine_)
    if (done.count(c->id)) ranked.push_back(c);
  auto badness = [&](const eval::SuiteCase* c) {
    const eval::CaseResult& r = done.at(c->id);
    return std::pair<int, double>(r.pass ? 0 : 1, r.detour ? r.detour->ratio : 0.0);
  };
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](auto* x, auto* y) { return badness(x) > badness(y); });
  for (int k = 0; k < std::min<int>(a.worst, static_cast<int>(ranked.size())); ++k) {
    const eval::SuiteCase& c = *ranked[k];
    if (!done[c.id].media.empty()) continue;  // rendered by an earlier, resumed run
    std::fprintf(stderr, "rendering worst case %d: %s\n", k + 1, c.id.c_str());
    const CaseRunner::Outcome o = runner_->run(c);
    if (undrivable(o.plan)) continue;
    attach_media(*runner_, c, o, a.out, done[c.id]);
  }
  std::vector<eval::CaseResult> ordered;
  for (const eval::SuiteCase* c : mine_)
    if (auto it = done.find(c->id); it != done.end()) ordered.push_back(it->second);
  const eval::StressSummary s = eval::stress_summary(ordered);
  const nlohmann::json doc = {{"schema_version", eval::kCaseResultSchema},
                              {"scene", a.scene},
                              {"runs", a.runs},
                              {"closures", a.closures},
                              {"seed", a.seed},
                              {"mode", a.mode},
                              {"iterations", a.iterations},
                              {"near_m", {a.near_min, a.near_max}},
                              {"rate_per_s", a.rate},
                              {"reopen_after_s", a.reopen_after},
                              {"shard", a.shard},
                              {"summary", s.to_json()}};
  os::write_file_atomic(a.out + "/summary.json", doc.dump(2) + "\n");
  const auto count = [](std::size_t n) { return std::to_string(n); };
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"runs", count(s.runs)},
      {"success where a route existed",
       num(100 * s.success_when_route_existed, "%.1f") + "% of " + count(s.route_existed)},
      {"NoRoute declared where none existed",
       count(s.no_route_declared) + " of " + count(s.no_route_runs)},
      {"NoRoute declared wrongly", count(s.no_route_declared_wrongly)},
      {"detection latency", stats_text(s.detection_latency_s, 1, " s")},
      {"replan time", stats_text(s.replan_s, 1000, " ms")},
      {"from-scratch plan time", stats_text(s.replan_from_scratch_s, 1000, " ms")},
      {"replan / from scratch", stats_text(s.replan_over_scratch)},
      {"replan length / from-scratch length", stats_text(s.replan_length_over_scratch)},
      {"subproblems solved / reused",
       count(s.subproblems_solved) + " / " + count(s.subproblems_reused)},
      {"detour ratio", stats_text(s.detour_ratio)},
      {"contacts", count(s.contacts)},
      {"crashes", count(s.crashes)},
      {"false detections", count(s.false_detections)}};
  for (const auto& [k, v] : rows) std::printf("%-38s %s\n", k.c_str(), v.c_str());
  const CampaignOutput out{a.out, "", false, rows};
  return {rows, finish_campaign(suite_, mine_, done, out), s.to_json()};
}

}  // namespace snav::harness
