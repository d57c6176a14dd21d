#include "snav/planner/snav_planner.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "snav/geometric/path_shortener.h"

namespace snav::planner {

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

std::vector<geometric::ProgressSample> plan_progress(const std::vector<SubproblemResult>& subs,
                                                     Clock::time_point start) {
  struct Event {
    double seconds;
    std::size_t k;
    geometric::ProgressSample sample;
  };
  std::vector<Event> events;
  for (std::size_t k = 0; k < subs.size(); ++k) {
    const SubproblemResult& s = subs[k];
    if (s.reused) {
      events.push_back({0.0, k, {0.0, s.result.length, 0}});
      continue;
    }
    const double offset = std::chrono::duration<double>(s.result.made - start).count();
    for (const geometric::ProgressSample& p : s.result.progress)
      events.push_back({offset + p.seconds, k, p});
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.seconds < b.seconds; });
  std::vector<double> cost(subs.size(), std::numeric_limits<double>::infinity());
  std::vector<long> iterations(subs.size(), 0);
  std::vector<geometric::ProgressSample> out;
  for (std::size_t i = 0; i < events.size(); ++i) {
    cost[events[i].k] = events[i].sample.best_cost;
    iterations[events[i].k] = events[i].sample.iterations;
    if (i + 1 < events.size() && events[i + 1].seconds == events[i].seconds) continue;
    geometric::ProgressSample total{std::max(0.0, events[i].seconds), 0.0, 0};
    for (std::size_t k = 0; k < subs.size(); ++k) {
      total.best_cost += cost[k];
      total.iterations += iterations[k];
    }
    out.push_back(total);
  }
  return out;
}

double SnavPlanner::planning_budget(double effort) const {
  const bool reserve = settings_.shorten && settings_.tighten;
  return effort * settings_.time_budget * (reserve ? 1.0 - settings_.tighten_share : 1.0);
}

SnavPlanner::SnavPlanner(const map::GlobalMap& map, const PlannerSettings& settings)
    : map_(map),
      settings_(validated(settings)),
      graph_(map, settings.semantic),
      solver_(map, settings_) {}

geometric::GeometricResult SnavPlanner::solve_whole(const map::Point& start, const map::Point& goal,
                                                    const geometric::PlanningRegion& region,
                                                    geometric::Validity validity,
                                                    const geometric::PlanningRegion* valid_region,
                                                    double effort, double budget) const {
  geometric::GeometricProblem gp =
      geometric_problem(settings_, start, goal, region, validity, budget, settings_.seed);
  gp.iterations = scaled_iterations(settings_.iterations, effort);
  gp.validity_region = valid_region;
  gp.deadline = query_deadline_;
  return geometric::solve(map_, gp);
}

Plan SnavPlanner::plan(const semantic::Endpoint& start, const semantic::Endpoint& goal,
                       double effort) {
  if (!(effort > 0 && effort <= 1))
    throw std::invalid_argument("planning effort " + std::to_string(effort) +
                                ": must be in (0, 1]");
  const auto t0 = Clock::now();
  // Time-bounded, the budget is the deadline; iteration-bounded, `wall_limit` is (if set).
  const double wall = settings_.iterations <= 0 ? effort * settings_.time_budget
                                                : settings_.wall_limit;
  query_deadline_.reset();
  if (wall > 0)
    query_deadline_ = t0 + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(wall));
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
  const bool irrt = settings_.mode == Mode::Irrt;
  const geometric::Validity validity = irrt ? settings_.irrt_validity : geometric::Validity::Region;
  const geometric::PlanningRegion& region = irrt ? whole : f_r;
  // Plain IRRT* samples the map's box; with contour validity its tests are exact against the
  // whole free space (every room and open doorway), not the SDF's checks every 2 cm.
  const geometric::PlanningRegion* valid_region = nullptr;
  if (irrt && validity == geometric::Validity::Region) {
    if (!free_space_ || free_space_blocked_ != graph_.blocked_doorways()) {
      std::vector<sgraph::Id> rooms, doors;
      for (const map::RoomContour& r : map_.rooms()) rooms.push_back(r.id);
      for (const map::DoorwayPassage& d : map_.doorways()) doors.push_back(d.id);
      free_space_ =
          geometric::PlanningRegion::from_map(map_, rooms, doors, keep, graph_.blocked_doorways());
      free_space_blocked_ = graph_.blocked_doorways();
    }
    valid_region = &*free_space_;
  }

  if (settings_.mode == Mode::Sps) {
    // The opening keeps a centimetre more than the radius from the jambs: valid all along.
    const double opening = settings_.doorway_goals ? settings_.robot_radius + 0.01 : -1;
    // The planners' share of the budget counts from the query's start: building F_R and
    // the semantic search are part of it.
    plan.subproblems = solver_.solve(
        split_route(plan.route, map_, start.point, goal.point, opening),
        std::max(1e-4, planning_budget(effort) - since(t0)), graph_.blocked_doorways(), effort,
        std::max(1e-4, effort * settings_.time_budget - since(t0)),
        settings_.iterations > 0 ? query_deadline_ : std::nullopt);
  } else {
    SubproblemResult one;
    one.problem.start = start.point;
    one.problem.goal = goal.point;
    one.problem.doorways = plan.route.doorways;
    one.result = solve_whole(start.point, goal.point, region, validity, valid_region, effort,
                             std::max(1e-4, planning_budget(effort) - since(t0)));
    if (!one.result.solved && effort < 1)  // as the Subproblem Solver: never lose a path to it
      one.result = solve_whole(start.point, goal.point, region, validity, valid_region, 1.0,
                               std::max(1e-4, planning_budget(1.0) - since(t0)));
    plan.subproblems.push_back(one);
  }
  plan.geometric_seconds = since(t1);
  plan.progress = plan_progress(plan.subproblems, t0);

  bool all = true;
  for (const SubproblemResult& s : plan.subproblems) {
    plan.samples += s.reused ? 0 : s.result.samples;
    (s.reused ? plan.reused_subproblems : plan.planned_subproblems) += 1;
    plan.solved_subproblems += s.result.solved;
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
  // A time-bounded query ends at its budget, the final optimisation included.
  const geometric::Deadline deadline = query_deadline_;
  plan.path = settings_.shorten
                  ? geometric::shorten_path(
                        map_, plan.raw_path,
                        {&region, validity, settings_.robot_radius, settings_.motion_resolution,
                         settings_.seed, valid_region},
                        {settings_.shorten_rounds,
                         settings_.tighten ? &settings_.tightening : nullptr, deadline})
                  : plan.raw_path;
  plan.shorten_seconds = since(t2);
  plan.length = geometric::path_length(plan.path);
  plan.status = PlanStatus::Success;
  plan.total_seconds = since(t0);
  return plan;
}

}  // namespace snav::planner
