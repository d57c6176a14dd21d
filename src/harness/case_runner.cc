#include "snav/harness/case_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "snav/eval/run_metrics.h"
#include "snav/eval/timeline_plot.h"
#include "snav/harness/plan_report.h"
#include "snav/harness/run_report.h"
#include "snav/os/output_file.h"
#include "snav/planner/path_file.h"
#include "snav/planner/snav_planner.h"
#include "snav/semantic/endpoint.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sim/drive_limits.h"
#include "snav/sim/urdf_importer.h"
#ifdef SNAV_WITH_RENDER
#include "snav/harness/plan_overlays.h"
#endif

namespace snav::harness {

LoadedMap load_map(const SceneSource& source) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  sgraph::LoadedScene loaded = sgraph::load_scene(source.scene, source.doorways);
  const auto t1 = Clock::now();
  map::GlobalMap m = [&] {
    try {
      return map::GlobalMap::build(loaded.scene, source.map);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(source.scene + ": " + e.what());  // name the file
    }
  }();
  const auto t2 = Clock::now();
  return {std::move(loaded), std::move(m), std::chrono::duration<double>(t1 - t0).count(),
          std::chrono::duration<double>(t2 - t1).count()};
}

double planning_radius(const sim::RobotModel& robot, const sim::TrackingBound& bound, double margin,
                       double floor) {
  return std::max(floor, sim::planning_radius(robot, std::max(margin, bound.margin)));
}

std::optional<sim::RunStatus> undrivable(const planner::Plan& plan) {
  switch (plan.status) {
    case planner::PlanStatus::NoRoute:
      return sim::RunStatus::NoRoute;
    case planner::PlanStatus::PlanFailed:
      return sim::RunStatus::PlanFailed;
    case planner::PlanStatus::Success:
      return std::nullopt;
  }
  return sim::RunStatus::PlanFailed;
}

RenderPolicy parse_render_policy(const std::string& s) {
  if (s == "none") return RenderPolicy::None;
  if (s == "failures") return RenderPolicy::Failures;
  if (s == "all") return RenderPolicy::All;
  throw std::invalid_argument("--render '" + s + "': use failures, all or none");
}

namespace {

/// A scene's cache key: every input its map is built from.
std::string scene_key(const SceneSource& s) {
  const map::MapSettings& m = s.map;
  char settings[256];
  std::snprintf(settings, sizeof settings, "%.17g %.17g %.17g %.17g %.17g %.17g", m.sdf_resolution,
                m.sdf_margin, m.overlap_tolerance, m.passage.snap_distance, m.passage.overlap,
                m.passage.end_tolerance);
  return s.scene + '\n' + s.doorways + '\n' + settings;
}

}  // namespace

const LoadedMap& CaseRunner::scene(const SceneSource& source) {
  const std::string key = scene_key(source);
  std::lock_guard<std::mutex> lock(mu_);
  auto it = scenes_.find(key);
  if (it == scenes_.end())
    it = scenes_.emplace(key, std::make_unique<LoadedMap>(load_map(source))).first;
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

const geometric::ExactOptimum& CaseRunner::exact_optimum(const SceneSource& source, double radius) {
  const map::GlobalMap& m = scene(source).map;
  std::lock_guard<std::mutex> lock(mu_);
  auto& g = optima_[{scene_key(source), radius}];
  if (!g) g = std::make_unique<geometric::ExactOptimum>(m.free_space(), radius);
  return *g;
}

CaseRunner::Settings CaseRunner::settings(const CaseSpec& s) {
  Settings out{s.planner, s.run};
  // std::max would pass a NaN margin through as the planning radius.
  if (!(std::isfinite(s.margin) && s.margin >= 0 && s.margin <= CaseSpec::kMaxMargin)) {
    char m[160];
    std::snprintf(m, sizeof m,
                  "margin %g m: must be in [0, %g] m (fix: give the clearance to "
                  "keep beyond the footprint)",
                  s.margin, CaseSpec::kMaxMargin);
    throw std::invalid_argument(m);
  }
  out.planner.robot_radius =
      planning_radius(robot(s.robot), tracking(s.robot), s.margin, s.planner.robot_radius);
  out.planner.validate();
  out.run.scene.wall_height = scene(s.scene).loaded.scene.wall_height;
  return out;
}

namespace {

std::string point_text(const map::Point& p) {
  char b[96];
  std::snprintf(b, sizeof b, "%.6f,%.6f", p.x(), p.y());
  return b;
}

}  // namespace

std::pair<semantic::Endpoint, semantic::Endpoint> CaseRunner::endpoints(const CaseSpec& s) {
  const map::GlobalMap& m = scene(s.scene).map;
  if (s.path.empty())
    return {semantic::resolve_endpoint(s.from, m), semantic::resolve_endpoint(s.to, m)};
  std::pair<semantic::Endpoint, semantic::Endpoint> out;
  for (const bool start : {true, false}) {
    const std::string& text = start ? s.from : s.to;
    const map::Point& end = start ? s.path.front() : s.path.back();
    const std::string which = (s.path_source.empty() ? std::string() : s.path_source + ": ") +
                              "the path's " + (start ? "first" : "last");
    semantic::Endpoint e = [&] {
      try {
        return semantic::resolve_endpoint(text.empty() ? point_text(end) : text, m);
      } catch (const std::invalid_argument& err) {
        throw std::invalid_argument(which + " waypoint: " + err.what());
      }
    }();
    const double off = std::hypot(e.point.x() - end.x(), e.point.y() - end.y());
    if (!text.empty() && off > kPathEndTolerance)
      throw std::invalid_argument(
          which + " waypoint (" + point_text(end) + ") lies " + std::to_string(off) + " m from " +
          (start ? "--from '" : "--to '") + text +
          "' (fix: give the path's own ends, or drop --from/--to to take them)");
    (start ? out.first : out.second) = e;
  }
  return out;
}

void CaseRunner::check_path_start(const CaseSpec& s) {
  if (s.path.empty()) return;
  if (s.path.size() < 2)
    throw std::invalid_argument(
        (s.path_source.empty() ? std::string() : s.path_source + ": ") +
        "the path has one waypoint (after repeated ones are dropped): nothing to drive (fix: "
        "give a path of two waypoints or more)");
  const sim::RobotModel& bot = robot(s.robot);
  // The robot is placed at the path's start: overlapping a wall there, MuJoCo's contact
  // forces would throw it across the map before the first control step.
  const map::Point& p = s.path.front();
  const double room = scene(s.scene).map.sdf().distance(p.x(), p.y());
  if (room < bot.footprint_radius) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "is %.3f m from a wall, less than the robot's footprint "
                  "radius %.3f m",
                  room, bot.footprint_radius);
    throw std::invalid_argument(
        (s.path_source.empty() ? std::string() : s.path_source + ": ") +
        "the path's first waypoint (" + point_text(p) + ") " + why +
        ": the robot cannot stand there (fix: start the path where the robot fits)");
  }
}

void CaseRunner::check(const CaseSpec& s) {
  const sim::RobotModel& bot = robot(s.robot);
  endpoints(s);
  if ((!s.path.empty() || planner_) && !s.block.empty())
    throw std::invalid_argument(
        "a given path or another planner has no semantic layer to block doorways in (fix: drop "
        "the blocked doorways, or plan with S-Nav)");
  check_path_start(s);
  const sim::RunSettings rs = settings(s).run;
  rs.validate();
  sim::fit_tracker(bot, sim::drive_limits(bot, rs.scene), rs.tracker);
}

CaseRunner::Outcome CaseRunner::run(const CaseSpec& s, const ObserverFactory& observe) {
  const map::GlobalMap& m = scene(s.scene).map;
  const sim::RobotModel& bot = robot(s.robot);
  const sim::TrackingBound& bound = tracking(s.robot);
  const Settings resolved = settings(s);
  const planner::PlannerSettings& ps = resolved.planner;
  const sim::RunSettings& rs = resolved.run;
  planner::SnavPlanner planner(m, ps);
  for (sgraph::Id d : s.block) planner.block_doorway(d);
  const auto [from, to] = endpoints(s);
  Outcome o;
  o.radius = ps.robot_radius;
  // Another planner's path (a file's, or a plugged-in planner's) is driven as it is.
  std::unique_ptr<planner::PathPlanner> other;
  if (!s.path.empty())
    other = std::make_unique<planner::GivenPath>(s.path);
  else if (planner_)
    other = planner_(m);
  std::string mode = planner::to_string(ps.mode), planner_message;
  if (other) {
    planner::PathRequest req{&m, from, to, ps.robot_radius, ps.time_budget, ps.iterations, ps.seed};
    const auto t0 = std::chrono::steady_clock::now();
    const planner::PlannedPath answer = other->plan(req);
    o.plan = planner::plan_of(
        req, answer, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    mode = other->name();
    if (!answer.message.empty()) planner_message = answer.message;
    if (answer.status == planner::PlanStatus::Success && o.plan.status != answer.status)
      planner_message = other->name() + " answered Success without a path of finite points";
  } else {
    o.plan = planner.plan(from, to);
  }
  if (const auto status = undrivable(o.plan)) {
    o.run.status = *status;
    o.run.message = planner_message;
  } else {
    const std::shared_ptr<sim::RunObserver> observer = observe ? observe(m, o.plan) : nullptr;
    const std::unique_ptr<sim::Controller> controller = controller_ ? controller_() : nullptr;
    if (s.replan && !other) {
      nav::ReplanningNavigator navigator(m, planner, o.plan, nav_);
      o.run =
          sim::drive_path(m, bot, o.plan.path, rs, observer.get(), &navigator, controller.get());
      o.detections = navigator.detections();
      o.replans = navigator.replans();
    } else {
      o.run = sim::drive_path(m, bot, o.plan.path, rs, observer.get(), nullptr, controller.get());
    }
  }
  // The optimum of the query with the closures the planner knows of is not the free map's;
  // it is measured for unblocked queries only.
  if (s.block.empty())
    o.optimum =
        exact_optimum(s.scene, ps.robot_radius).shortest(from.point, to.point, &o.optimum_path);

  eval::CaseResult& r = o.result;
  r.status = o.run.status;
  r.message = o.run.message;
  r.mode = mode;
  r.contacts = o.run.contacts;
  nlohmann::json& j = r.figures;
  j = run_figures(o.plan, o.run, bot);
  j["tracking"] = tracking_json(bound);
  r.wall = eval::WallTimes{
      o.plan.total_seconds, o.run.wall_seconds, o.run.real_time_factor(), {}, std::nullopt};
  add_perception(r, m, from, to, ps.robot_radius, s.block, s.replan, o.detections, o.replans,
                 o.run);
  j["scene"] = s.scene.scene;
  j["planner"] = ps.planner;
  j["from"] = s.from.empty() ? from.text : s.from;
  j["to"] = s.to.empty() ? to.text : s.to;
  j["iterations"] = ps.iterations;
  // A time budget is written where it bounds the query: no iteration bound, or a wall limit.
  if (ps.iterations == 0 || ps.wall_limit > 0) j["time_budget_s"] = ps.time_budget;
  j["seed"] = ps.seed;
  j["settings"] = settings_json(ps);
  j["settings"]["max_time_s"] = rs.max_time;
  if (!undrivable(o.plan)) r.metrics = eval::run_metrics(o.run, o.optimum);
  if (!s.path.empty()) j["path_waypoints"] = s.path.size();
  if (!planner_message.empty()) j["planner_message"] = planner_message;
  if (o.optimum) {
    j["optimum_m"] = *o.optimum;
    if (o.plan.status == planner::PlanStatus::Success && *o.optimum > 0)
      j["ratio_to_optimum"] = o.plan.length / *o.optimum;
  }
  return o;
}

CaseSpec CaseRunner::spec(const eval::SuiteCase& c) {
  CaseSpec s;
  s.scene.scene = c.scene;
  s.robot = c.robot;
  s.from = c.from;
  s.to = c.to;
  planner::PlannerSettings& ps = s.planner;
  ps.mode = c.mode;
  ps.planner = c.planner;
  ps.iterations = c.iterations;
  if (c.time_budget > 0) ps.time_budget = c.time_budget;
  // `time:` with `iterations:` bounds the query's wall time as well.
  if (c.iterations > 0 && c.time_budget > 0) ps.wall_limit = c.time_budget;
  ps.seed = c.seed;
  ps.robot_radius = 0;  // the robot's own planning radius, nothing more
  s.run.max_time = c.max_time;
  s.run.door_events = c.doors;
  s.block = c.block;
  s.replan = c.replan;
  if (!c.path.empty()) {
    s.path = planner::load_path_file(c.path).points;
    s.path_source = c.path;
  }
  return s;
}

void CaseRunner::prepare(const eval::Suite& suite,
                         const std::vector<const eval::SuiteCase*>& cases) {
  for (const eval::SuiteCase* c : cases) {
    const std::string tag = "case '" + c->id + "'";
    const sgraph::SourceLocation at{suite.file, c->line};
    if (c->robot.empty())
      throw sgraph::SceneError(at, tag, "has no `robot`", "name a URDF, e.g. models/diffbot.urdf");
    const CaseSpec s = [&] {
      try {
        return spec(*c);
      } catch (const std::invalid_argument& e) {
        throw sgraph::SceneError(at, tag, e.what(), "give a path file of waypoints");
      }
    }();
    const map::GlobalMap& m = scene(s.scene).map;
    robot(c->robot);
    try {
      endpoints(s);
    } catch (const std::exception& e) {
      throw sgraph::SceneError(at, tag, e.what(), "give x,y inside a room, a room id or name");
    }
    try {
      check_path_start(s);
    } catch (const std::invalid_argument& e) {
      throw sgraph::SceneError(at, tag, e.what(), "");
    }
    for (long d : c->block)
      if (!m.doorway(d))
        throw sgraph::SceneError(
            at, tag,
            "`block` names doorway " + std::to_string(d) + ", which " + c->scene + " does not have",
            "list the scene's doorway ids");
    for (const sim::DoorEvent& d : c->doors)
      if (!m.doorway(d.door))
        throw sgraph::SceneError(at, tag,
                                 "`doors` names doorway " + std::to_string(d.door) + ", which " +
                                     c->scene + " does not have",
                                 "list the scene's doorway ids");
    // Every setting the run will use, checked now: a bad one must refuse the campaign
    // before DIR is touched, not end each case in `Error`.
    try {
      check(s);
    } catch (const std::invalid_argument& e) {
      throw sgraph::SceneError(at, tag, e.what(), "give the case a setting in range");
    }
  }
}

CaseRunner::Outcome CaseRunner::run(const eval::SuiteCase& c, const ObserverFactory& observer) {
  return run(spec(c), observer);
}

std::map<std::string, std::string> CaseRunner::render(const eval::SuiteCase& c, const Outcome& o,
                                                      const std::string& dir) {
  const map::GlobalMap& m = scene(spec(c).scene).map;
  os::make_folder(dir);
  std::map<std::string, std::string> out;
  os::write_file_atomic(dir + "/plan.svg", plan_svg(m, o.plan, o.optimum_path));
  out["plan"] = "plan.svg";
  if (!undrivable(o.plan)) {
    os::write_file_atomic(dir + "/timeline.svg",
                          eval::timeline_svg(o.run, c.id + ": speed and clearance over time"));
    out["timeline"] = "timeline.svg";
  }
#ifdef SNAV_WITH_RENDER
  if (!undrivable(o.plan)) {
    std::lock_guard<std::mutex> lock(render_mu_);
    render::RenderSettings r;
    r.summary = dir + "/summary.png";
    r.video = dir + "/run.mp4";
    // The same run again: planning and driving repeat from the seed.
    run(c, [&r](const map::GlobalMap& map, const planner::Plan& plan) {
      return std::make_shared<render::RunRenderer>(map, plan_overlays(plan), r);
    });
    out["summary"] = "summary.png";
    out["video"] = "run.mp4";
  }
#endif
  return out;
}

}  // namespace snav::harness
