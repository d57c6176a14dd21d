#include "geometric/geometric_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "geometric/opening_goal.h"
#include "geometric/planner_registry.h"
#include "geometric/region_samplers.h"
#include "geometric/space_setup.h"
#include "geometric/validity_checkers.h"

namespace snav::geometric {

namespace ob = ompl::base;

double path_length(const std::vector<map::Point>& path) {
  double L = 0;
  for (std::size_t k = 1; k < path.size(); ++k)
    L += std::hypot(path[k].x() - path[k - 1].x(), path[k].y() - path[k - 1].y());
  return L;
}

GeometricResult solve(const map::GlobalMap& map, const GeometricProblem& pb) {
  if (!pb.region) throw std::invalid_argument("geometric problem without a planning region");
  if (!(pb.radius >= 0)) throw std::invalid_argument("robot radius must be >= 0");
  if (!(pb.time_budget > 0) && pb.iterations <= 0)
    throw std::invalid_argument("time budget must be > 0 s (or give an iteration count)");
  if (!(pb.wall_limit > 0)) throw std::invalid_argument("wall_limit must be > 0 s");
  init_ompl();
  GeometricResult out;
  SpaceSetup setup = make_space(map, *pb.region, pb.validity, pb.radius, pb.motion_resolution,
                                pb.seed, pb.validity_region);
  const ob::SpaceInformationPtr& si = setup.si;
  const ob::StateSpacePtr& space = si->getStateSpace();
  ob::ScopedState<> start(space), goal(space);
  start[0] = pb.start.x();
  start[1] = pb.start.y();
  // The goal's point nearest the start: the end of the straight line, the optimum's bound.
  const map::Point nearest =
      pb.goal_opening ? map::closest_on_segment(pb.start, pb.goal_opening->a, pb.goal_opening->b)
                      : pb.goal;
  goal[0] = nearest.x();
  goal[1] = nearest.y();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  if (pb.goal_opening) {
    pdef->setGoal(std::make_shared<OpeningGoal>(si, pb.goal_opening->a, pb.goal_opening->b,
                                                pb.seed + 104729u));
  } else {
    pdef->setGoalState(goal);
  }
  pdef->setOptimizationObjective(
      std::make_shared<RegionPathLengthObjective>(si, *pb.region, setup.counter, pb.seed));

  auto collect_checks = [&] {
    out.validity_checks = setup.validity_checks();
    out.samples = setup.counter->samples.load();
  };
  if (!si->isValid(start.get()) || !si->isValid(goal.get())) {
    collect_checks();
    return out;  // an endpoint without clearance: unsolvable, not a set-up error
  }
  const auto t0 = std::chrono::steady_clock::now();
  // The cheapest exact test first: a valid straight line to the goal's nearest point is the
  // optimum, found without sampling (and out of reach of RRT*'s goal bias when the tree's
  // nearest vertex to a doorway cannot see it).
  if (pb.stop_when_straight && si->checkMotion(start.get(), goal.get())) {
    out.path = {pb.start, nearest};
    out.length = path_length(out.path);
    out.solved = out.straight = true;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    collect_checks();
    return out;
  }

  ob::PlannerPtr planner = make_planner(pb.planner, si, pb.seed);
  planner->setProblemDefinition(pdef);
  planner->setup();

  // Stop early once the solution is the straight line: nothing is left to improve, and
  // the rest of the budget is better spent elsewhere (the next subproblem).
  const double lower_bound = std::hypot(nearest.x() - pb.start.x(), nearest.y() - pb.start.y());
  // RRT* and BIT* hand their solution to the problem definition only when solve() returns,
  // so their best cost is read from the planner itself.
  const auto* rrt = dynamic_cast<const ompl::geometric::RRTstar*>(planner.get());
  const auto* bit = dynamic_cast<const ompl::geometric::BITstar*>(planner.get());
  const bool stop_early = pb.stop_when_straight;
  auto converged = [&pdef, rrt, bit, lower_bound, stop_early] {
    if (!stop_early) return false;
    const double limit = lower_bound * (1.0 + 1e-9);
    if (rrt) return rrt->bestCost().value() <= limit;
    if (bit) return bit->bestCost().value() <= limit;
    if (!pdef->hasExactSolution()) return false;
    return pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->length() <= limit;
  };
  ob::PlannerStatus status;
  if (pb.iterations > 0) {
    // Counts evaluations of the condition (once per planner iteration); atomic because PRM*
    // evaluates it from its roadmap thread too.
    std::atomic<long> left{pb.iterations};
    std::atomic<bool> over_wall{false};
    const auto wall_deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(pb.wall_limit);
    status = planner->solve(ob::PlannerTerminationCondition([&] {
      if (left-- <= 0 || converged()) return true;
      // The clock is read once per 256 iterations: cheap, and still within a millisecond.
      if ((left & 255) == 0 && std::chrono::steady_clock::now() >= wall_deadline) over_wall = true;
      return over_wall.load();
    }));
    out.wall_limited = over_wall;
  } else {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(pb.time_budget);
    // The clock (a vDSO call, ~7% of a planning run in perf) is read on every fourth
    // evaluation of the condition only: iterations are tens of microseconds apart.
    unsigned calls = 0;
    bool over = false;
    status = planner->solve(ob::PlannerTerminationCondition([&] {
      if (!over && (calls++ & 3u) == 0) over = std::chrono::steady_clock::now() >= deadline;
      return over || converged();
    }));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  collect_checks();
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    const auto* path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    for (std::size_t k = 0; k < path->getStateCount(); ++k)
      out.path.push_back(to_point(path->getState(k)));
    out.length = path_length(out.path);
    out.solved = true;
  }
  return out;
}

}  // namespace snav::geometric
