#include "cli/case_runner.h"

#include <filesystem>
#include <set>

#include "cli/output_file.h"
#include "cli/plan_report.h"
#include "cli/run_report.h"
#include "snav/semantic/endpoint.h"
#include "snav/semantic/semantic_graph.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sim/drive_limits.h"
#include "snav/sim/urdf_importer.h"
#include "snav/planner/snav_planner.h"
#ifdef SNAV_WITH_RENDER
#include "cli/plan_overlays.h"
#endif

namespace snav::cli {

RenderPolicy parse_render_policy(const std::string& s) {
  if (s == "none") return RenderPolicy::None;
  if (s == "failures") return RenderPolicy::Failures;
  if (s == "all") return RenderPolicy::All;
  throw std::invalid_argument("--render '" + s + "': use failures, all or none");
}

const CaseRunner::Scene& CaseRunner::scene(const std::string& path) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = scenes_.find(path);
  if (it == scenes_.end()) {
    const sgraph::LoadedScene s = sgraph::load_scene(path);
    it = scenes_
             .emplace(path, std::make_unique<Scene>(
                                Scene{map::GlobalMap::build(s.scene), s.scene.wall_height}))
             .first;
  }
  return *it->second;
}

const sim::RobotModel& CaseRunner::robot(const std::string& path) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = robots_.find(path);
  if (it == robots_.end())
    it = robots_.emplace(path, std::make_unique<Robot>(Robot{sim::import_urdf(path), {}})).first;
  return it->second->model;
}

const sim::TrackingBound& CaseRunner::tracking(const std::string& path) {
  const sim::RobotModel& model = robot(path);
  // Measured under the lock: once per robot, and a second thread wanting it would wait anyway.
  std::lock_guard<std::mutex> lock(mu_);
  Robot& r = *robots_.at(path);
  if (!r.bound) r.bound = sim::measure_tracking_bound(model, sim::RunSettings{});
  return *r.bound;
}

double CaseRunner::planning_radius(const std::string& path) {
  return sim::planning_radius(robot(path), tracking(path).margin);
}

const geometric::ExactOptimum& CaseRunner::exact_optimum(const std::string& path, double radius) {
  const map::GlobalMap& m = scene(path).map;
  std::lock_guard<std::mutex> lock(mu_);
  auto& g = optima_[{path, radius}];
  if (!g) g = std::make_unique<geometric::ExactOptimum>(m.free_space(), radius);
  return *g;
}

void CaseRunner::prepare(const eval::Suite& suite,
                         const std::vector<const eval::SuiteCase*>& cases) {
  for (const eval::SuiteCase* c : cases) {
    const std::string tag = "case '" + c->id + "'";
    const sgraph::SourceLocation at{suite.file, c->line};
    if (c->robot.empty())
      throw sgraph::SceneError(at, tag, "has no `robot`", "name a URDF, e.g. models/diffbot.urdf");
    const map::GlobalMap& m = scene(c->scene).map;
    robot(c->robot);
    for (const std::string* end : {&c->from, &c->to}) {
      try {
        semantic::resolve_endpoint(*end, m);
      } catch (const std::exception& e) {
        throw sgraph::SceneError(at, tag, e.what(), "give x,y inside a room, a room id or name");
      }
    }
    for (long d : c->block)
      if (!m.doorway(d))
        throw sgraph::SceneError(
            at, tag,
            "`block` names doorway " + std::to_string(d) + ", which " + c->scene + " does not have",
            "list the scene's doorway ids");
    for (const eval::DoorChange& d : c->doors)
      if (!m.doorway(d.door))
        throw sgraph::SceneError(at, tag,
                                 "`doors` names doorway " + std::to_string(d.door) + ", which " +
                                     c->scene + " does not have",
                                 "list the scene's doorway ids");
    // Every setting the run will use, checked now: a bad one must refuse the campaign
    // before DIR is touched, not end each case in `Error`.
    try {
      planner_settings(*c).validate();
      const sim::RunSettings rs = run_settings(*c);
      rs.validate();
      const sim::RobotModel& bot = robot(c->robot);
      sim::fit_tracker(bot, sim::drive_limits(bot, rs.scene), rs.tracker);
    } catch (const std::invalid_argument& e) {
      throw sgraph::SceneError(at, tag, e.what(), "give the case a setting in range");
    }
  }
}

planner::PlannerSettings CaseRunner::planner_settings(const eval::SuiteCase& c) {
  planner::PlannerSettings ps;
  ps.mode = planner::parse_mode(c.mode);
  ps.planner = c.planner;
  ps.iterations = c.iterations;
  if (c.time_budget > 0) ps.time_budget = c.time_budget;
  // `time:` with `iterations:` bounds the query's wall time as well.
  if (c.iterations > 0 && c.time_budget > 0) ps.wall_limit = c.time_budget;
  ps.seed = c.seed;
  ps.robot_radius = planning_radius(c.robot);
  return ps;
}

sim::RunSettings CaseRunner::run_settings(const eval::SuiteCase& c) {
  sim::RunSettings rs;
  rs.max_time = c.max_time;
  rs.scene.wall_height = scene(c.scene).wall_height;
  for (const eval::DoorChange& d : c.doors)
    rs.door_events.push_back({d.door, d.time, d.closed, d.within});
  return rs;
}

CaseRunner::Outcome CaseRunner::run(const eval::SuiteCase& c, sim::RunObserver* observer) {
  const map::GlobalMap& m = scene(c.scene).map;
  const sim::RobotModel& bot = robot(c.robot);
  planner::PlannerSettings ps = planner_settings(c);
  ps.validate();
  planner::SnavPlanner planner(m, ps);
  for (long d : c.block) planner.block_doorway(d);
  const semantic::Endpoint from = semantic::resolve_endpoint(c.from, m);
  const semantic::Endpoint to = semantic::resolve_endpoint(c.to, m);
  Outcome o;
  o.plan = planner.plan(from, to);
  std::vector<nav::Detection> detections;
  std::vector<nav::Replan> replans;
  if (const auto status = undrivable(o.plan)) {
    o.run.status = *status;
  } else if (c.replan) {
    nav::ReplanningNavigator navigator(m, planner, o.plan, nav_);
    o.run = sim::drive_path(m, bot, o.plan.path, run_settings(c), observer, &navigator);
    detections = navigator.detections();
    replans = navigator.replans();
  } else {
    o.run = sim::drive_path(m, bot, o.plan.path, run_settings(c), observer);
  }
  nlohmann::json& j = o.json;
  j = run_json(o.plan, o.run, bot);
  j["tracking"] = tracking_json(tracking(c.robot));
  add_perception_json(j, m, from, to, ps.robot_radius, c.block, c.replan, detections, replans,
                      o.run);
  j["mode"] = c.mode;
  j["planner"] = c.planner;
  j["from"] = c.from;
  j["to"] = c.to;
  j["iterations"] = c.iterations;
  if (c.time_budget > 0) j["time_budget_s"] = c.time_budget;
  j["seed"] = c.seed;
  // The optimum of the query with the closures the planner knows of is not the free map's;
  // the ratio is reported for unblocked cases only.
  if (c.block.empty()) {
    if (const std::optional<double> best =
            exact_optimum(c.scene, ps.robot_radius).shortest(from.point, to.point)) {
      j["optimum_m"] = *best;
      if (o.plan.status == planner::PlanStatus::Success && *best > 0)
        j["ratio_to_optimum"] = o.plan.length / *best;
    }
  }
  j["wall"]["planning_s"] = o.plan.total_seconds;
  j["wall"]["simulation_s"] = o.run.wall_seconds;
  return o;
}

std::map<std::string, std::string> CaseRunner::render(const eval::SuiteCase& c, const Outcome& o,
                                                      const std::string& dir) {
  const map::GlobalMap& m = scene(c.scene).map;
  make_folder(dir);
  std::map<std::string, std::string> out;
  std::vector<map::Point> best_path;
  if (c.block.empty()) {
    const semantic::Endpoint from = semantic::resolve_endpoint(c.from, m);
    const semantic::Endpoint to = semantic::resolve_endpoint(c.to, m);
    exact_optimum(c.scene, planning_radius(c.robot))
        .shortest(from.point, to.point, &best_path);
  }
  write_file_atomic(dir + "/plan.svg", plan_svg(m, o.plan, best_path));
  out["plan"] = "plan.svg";
#ifdef SNAV_WITH_RENDER
  if (!undrivable(o.plan)) {
    std::lock_guard<std::mutex> lock(render_mu_);
    render::RenderSettings r;
    r.summary = dir + "/summary.png";
    r.video = dir + "/run.mp4";
    render::RunRenderer renderer(m, plan_overlays(o.plan), r);
    run(c, &renderer);  // the same run again: planning and driving repeat from the seed
    out["summary"] = "summary.png";
    out["video"] = "run.mp4";
  }
#endif
  return out;
}

}  // namespace snav::cli
