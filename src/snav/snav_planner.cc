#include "snav/snav_planner.h"

#include <chrono>

#include "geometric/path_shortener.h"

namespace snav::snav {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

PlannerSettings validated(const PlannerSettings& s) {
  s.validate();
  return s;
}
}  // namespace

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Success:
      return "Success";
    case PlanStatus::NoRoute:
      return "NoRoute";
    case PlanStatus::PlanFailed:
      return "PlanFailed";
  }
  return "?";
}

SnavPlanner::SnavPlanner(const map::GlobalMap& map, const PlannerSettings& settings)
    : map_(map),
      settings_(validated(settings)),
      graph_(map, settings.semantic),
      solver_(map, settings_) {}

geometric::GeometricResult SnavPlanner::solve_whole(const map::Point& start, const map::Point& goal,
                                                    const geometric::PlanningRegion& region,
                                                    geometric::Validity validity) const {
  return geometric::solve(map_, geometric_problem(settings_, start, goal, region, validity,
                                                  settings_.time_budget, settings_.seed));
}

Plan SnavPlanner::plan(const semantic::Endpoint& start, const semantic::Endpoint& goal) {
  const auto t0 = Clock::now();
  Plan plan;
  plan.start = start;
  plan.goal = goal;
  plan.route = graph_.search(start.room, start.point, goal.room, goal.point);
  plan.semantic_seconds = since(t0);
  if (settings_.mode != Mode::Irrt && !plan.route.found()) {
    plan.status = PlanStatus::NoRoute;
    plan.total_seconds = since(t0);
    return plan;
  }

  const auto t1 = Clock::now();
  // The region the path lives in, for planning (irrt, sgraphs) and for shortening (all).
  // Clearance is exact up to a little more than the radius: all validity needs.
  const double keep = settings_.robot_radius + 0.1;
  const geometric::PlanningRegion whole = geometric::PlanningRegion::from_box(map_.bounds());
  const geometric::PlanningRegion f_r =
      plan.route.found()
          ? geometric::PlanningRegion::from_map(map_, plan.route.rooms, plan.route.doorways, keep,
                                                graph_.blocked_doorways())
          : whole;
  const geometric::Validity validity =
      settings_.mode == Mode::Irrt ? geometric::Validity::Sdf : geometric::Validity::Region;
  const geometric::PlanningRegion& region = settings_.mode == Mode::Irrt ? whole : f_r;

  if (settings_.mode == Mode::Sps) {
    plan.subproblems = solver_.solve(split_route(plan.route, map_, start.point, goal.point),
                                     settings_.time_budget, graph_.blocked_doorways());
  } else {
    SubproblemResult one;
    one.problem = {start.point, goal.point, 0, plan.route.doorways};
    one.result = solve_whole(start.point, goal.point, region, validity);
    plan.subproblems.push_back(one);
  }
  plan.geometric_seconds = since(t1);

  bool all = true;
  for (const SubproblemResult& s : plan.subproblems) {
    plan.samples += s.reused ? 0 : s.result.samples;
    (s.reused ? plan.reused_subproblems : plan.solved_subproblems) += 1;
    all = all && s.result.solved;
    for (const map::Point& p : s.result.path)
      if (plan.raw_path.empty() || !boost::geometry::equals(plan.raw_path.back(), p))
        plan.raw_path.push_back(p);
  }
  if (!all) {
    plan.status = PlanStatus::PlanFailed;
    plan.raw_length = 0;
    plan.total_seconds = since(t0);
    return plan;
  }
  plan.raw_length = geometric::path_length(plan.raw_path);
  const auto t2 = Clock::now();
  plan.path = settings_.shorten
                  ? geometric::shorten_path(map_, plan.raw_path, region, validity,
                                            settings_.robot_radius, settings_.motion_resolution,
                                            settings_.shorten_rounds, settings_.seed)
                  : plan.raw_path;
  plan.shorten_seconds = since(t2);
  plan.length = geometric::path_length(plan.path);
  plan.status = PlanStatus::Success;
  plan.total_seconds = since(t0);
  return plan;
}

}  // namespace snav::snav
