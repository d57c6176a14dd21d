#include "snav/harness/jobs.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>

#include "snav/build_info.h"
#include "snav/eval/baseline.h"
#include "snav/eval/case_result.h"
#include "snav/eval/suite.h"
#include "snav/geometric/exact_optimum.h"
#include "snav/geometric/path_shortener.h"
#include "snav/harness/campaign_report.h"
#include "snav/harness/campaign_runner.h"
#include "snav/harness/map_summary.h"
#include "snav/harness/plan_report.h"
#include "snav/os/output_file.h"
#include "snav/planner/snav_planner.h"
#include "snav/semantic/endpoint.h"

namespace snav::harness {

nlohmann::json map_document(const LoadedMap& lm) {
  nlohmann::json j = map_summary_json(lm.loaded.scene, lm.map);
  j["warnings"] = lm.loaded.warnings;
  j["timing"] = {{"load_s", lm.load_seconds}, {"reconstruct_s", lm.build_seconds}};
  return j;
}

PlanJobResult run_plan_job(const map::GlobalMap& map, const PlanJob& job) {
  job.settings.validate();
  const semantic::Endpoint from = semantic::resolve_endpoint(job.from, map);
  const semantic::Endpoint to = semantic::resolve_endpoint(job.to, map);
  // A forbidden room may not be entered, so a query that starts or ends in one is a
  // contradiction in the input, not a NoRoute.
  for (const semantic::Endpoint* e : {&from, &to})
    if (std::find(job.avoid.begin(), job.avoid.end(), e->room) != job.avoid.end())
      throw std::invalid_argument(std::string(e == &from ? "--from" : "--to") + " '" + e->text +
                                  "' lies in room " + std::to_string(e->room) +
                                  ", which --avoid-room forbids (fix: drop --avoid-room " +
                                  std::to_string(e->room) + " or move the endpoint)");
  planner::SnavPlanner planner(map, job.settings);
  for (sgraph::Id d : job.block) planner.block_doorway(d);
  for (sgraph::Id r : job.avoid) planner.forbid_room(r);
  PlanJobResult r;
  r.plan = planner.plan(from, to);
  if (job.optimum) {
    const std::set<sgraph::Id> blocked(job.block.begin(), job.block.end()),
        avoided(job.avoid.begin(), job.avoid.end());
    const bool semantic_edits = job.settings.mode != planner::Mode::Irrt;
    const geometric::ExactOptimum exact(
        semantic_edits ? map.free_space_excluding(blocked, avoided) : map.free_space(),
        job.settings.robot_radius);
    r.optimum = exact.shortest(from.point, to.point, &r.optimum_path);
  }
  return r;
}

nlohmann::json plan_document(const map::GlobalMap& map, const PlanJob& job,
                             const PlanJobResult& result, const std::string& scene) {
  nlohmann::json j = plan_json(map, result.plan, result.optimum, result.optimum_path);
  if (result.plan.status == planner::PlanStatus::Success)
    j["valid_exact"] =
        geometric::path_is_valid(map, result.plan.path, job.settings.robot_radius - 1e-3);
  j["settings"] = settings_json(job.settings);
  j["scene"] = scene;
  j["provenance"] = provenance_json();
  return j;
}

namespace {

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
    j["path"] = points_json(r.path);
  }
  if (r.optimum) {
    j["optimum_m"] = *r.optimum;
    j["optimum_path"] = points_json(q.optimum_path);
  }
  if (r.success() && r.optimum) j["ratio_to_optimum"] = r.ratio();
  return j;
}

}  // namespace

BenchJobResult run_bench_job(const SceneSource& source, const LoadedMap& lm, const BenchJob& job,
                             const BenchProgress& on_progress) {
  const eval::BenchSettings& bench = job.bench;
  bench.validate();
  const bool files = !job.out.empty();
  if (files) {
    os::check_outputs(
        {{source.scene, source.doorways},
         {},
         {{job.out, {"runs.jsonl", "ompl_benchmark.log", "results.svg", "summary.json"}}}});
    os::make_folder(job.out);
  }
  const std::vector<eval::BenchQuery> queries = eval::make_queries(lm.map, bench);

  const std::string rows_path = job.out + "/runs.jsonl";
  // A killed benchmark keeps every finished run (flushed, not synced: rows are cheap to redo).
  std::optional<os::LineAppender> rows_file;
  if (files) rows_file.emplace(rows_path, os::LineAppender::Start::Empty, false);
  const std::size_t total = queries.size() * bench.modes.size();
  std::size_t done = 0, failed = 0;
  const eval::BenchMachine machine = eval::this_machine();  // the start date, as OMPL's
  const auto t0 = std::chrono::steady_clock::now();
  auto on_row = [&](const eval::BenchQuery& q, const eval::BenchRow& r) {
    if (rows_file) rows_file->append(row_json(q, r, bench).dump() + "\n");
    ++done;
    failed += !r.success();
    if (on_progress)
      on_progress(done, total, failed,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  const std::vector<eval::BenchRow> rows = eval::run_benchmark(lm.map, bench, queries, on_row);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (files) {
    os::write_file_atomic(
        job.out + "/ompl_benchmark.log",
        eval::ompl_benchmark_log(rows, bench, std::filesystem::path(source.scene).stem().string(),
                                 machine, seconds));
    char title[256];
    std::snprintf(title, sizeof title, "%s: %d queries, %.3g s budget, %s", source.scene.c_str(),
                  bench.queries, bench.planner.time_budget, bench.planner.planner.c_str());
    os::write_file_atomic(job.out + "/results.svg", eval::bench_figure_svg(rows, bench, title));
  }
  BenchJobResult result;
  result.modes = eval::bench_summary(rows, bench);
  result.summary = {{"schema_version", eval::kCaseResultSchema},
                    {"scene", source.scene},
                    {"queries", bench.queries},
                    {"seed", bench.seed},
                    {"settings", settings_json(bench.planner)},
                    {"modes", eval::bench_summary_json(result.modes)},
                    {"seconds", seconds},
                    {"provenance", provenance_json()}};
  if (files) os::write_file_atomic(job.out + "/summary.json", result.summary.dump(2) + "\n");
  return result;
}

RunJobResult run_case_job(CaseRunner& runner, const CaseSpec& spec,
                          const ObserverFactory& observe) {
  const LoadedMap& lm = runner.scene(spec.scene);
  for (const sim::DoorEvent& e : spec.run.door_events)
    if (!lm.map.doorway(e.door))
      throw std::invalid_argument("--door: " + spec.scene.scene + " has no doorway " +
                                  std::to_string(e.door));
  runner.check(spec);  // a speed the robot cannot reach, an endpoint outside the rooms
  RunJobResult out{runner.run(spec, observe), {}};
  out.result = out.outcome.result;
  out.result.case_id = "run";
  out.result.pass = out.outcome.run.status == sim::RunStatus::Success;
  out.result.provenance = provenance_json();
  return out;
}

namespace {

/// A regression job checked: its suite, this shard's cases (pointing into `suite`), the
/// render policy and the baseline it is judged by.
struct CheckedRegress {
  eval::Suite suite;
  std::vector<const eval::SuiteCase*> mine;
  RenderPolicy render = RenderPolicy::Failures;
  eval::Baseline baseline;
};

void check_regress(const RegressJob& job, CaseRunner& runner, CheckedRegress& c) {
  c.suite = eval::load_suite(job.suite);
  c.mine = shard_cases(c.suite, job.shard);
  c.render = parse_render_policy(job.render);
  if (job.update_baseline && job.baseline.empty())
    throw std::invalid_argument("--update-baseline needs --baseline FILE");
  // An updated baseline is rewritten from itself; it may replace no other input.
  os::check_outputs(
      {suite_inputs(c.suite),
       job.update_baseline ? std::vector<std::string>{job.baseline} : std::vector<std::string>{},
       {{job.out, campaign_writes()}}});
  if (!job.baseline.empty() && (!job.update_baseline || std::filesystem::exists(job.baseline)))
    c.baseline = eval::read_baseline(job.baseline);
  runner.prepare(c.suite, c.mine);
}

}  // namespace

eval::Suite check_regress_job(const RegressJob& job) {
  CaseRunner runner;
  CheckedRegress c;
  check_regress(job, runner, c);
  return c.suite;
}

RegressJobResult run_regress_job(const RegressJob& job) {
  // Everything that can refuse the input does so before DIR is touched.
  CaseRunner runner;
  CheckedRegress c;
  check_regress(job, runner, c);
  const eval::Suite& suite = c.suite;
  const std::vector<const eval::SuiteCase*>& mine = c.mine;
  const eval::Baseline& baseline = c.baseline;
  const RenderPolicy render = c.render;
  const Judge judge = regress_judge(baseline, job.update_baseline);
  CampaignRun campaign{job.out, job.jobs, job.resume, render, {}};
  campaign.fingerprints = fingerprint_cases(mine, regress_settings());
  const std::map<std::string, eval::CaseResult> done = run_campaign(mine, runner, campaign, judge);
  RegressJobResult out;
  out.tally = finish_campaign(suite, mine, done, {job.out, job.baseline, job.update_baseline, {}});
  out.document = campaign_document(job.out, out.tally);
  out.document["suite"] = suite.name;
  return out;
}

}  // namespace snav::harness
