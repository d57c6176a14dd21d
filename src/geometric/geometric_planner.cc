#include "snav/geometric/geometric_planner.h"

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
#include <limits>
#include <mutex>
#include <stdexcept>

#include "geometric/opening_goal.h"
#include "snav/geometric/planner_registry.h"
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

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
}  // namespace

struct GeometricSolver::Impl {
  GeometricProblem pb;
  SpaceSetup setup;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;  // null when the straight line solved it or it cannot be solved
  map::Point nearest;      // the goal's point nearest the start
  double lower_bound = 0;  // the straight line's length: no path is shorter
  GeometricResult out;
  // Condition evaluations over all runs; atomic and locked: PRM* evaluates the condition
  // from its roadmap thread too.
  std::atomic<long> iterations{0};
  std::mutex progress_mutex;

  void sample(double cost) {
    const std::lock_guard<std::mutex> lock(progress_mutex);
    out.progress.push_back({since(out.made), cost, iterations.load()});
  }
  // Once per planner iteration: reads the planner's best cost, changes nothing.
  void tick() {
    if (++iterations % kProgressEvery == 0) sample(best_cost());
  }

  void collect() {
    out.validity_checks = setup.validity_checks();
    out.samples = setup.counter->samples.load();
  }
  // Nothing is left to improve once the solution is the straight line. RRT* and BIT* hand
  // their solution to the problem definition only when solve() returns, so their best cost
  // is read from the planner itself.
  // The best solution's length so far, infinite before the first.
  double best_cost() const {
    if (rrt) return rrt->bestCost().value();
    if (bit) return bit->bestCost().value();
    if (!pdef->hasExactSolution()) return std::numeric_limits<double>::infinity();
    return pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->length();
  }
  bool at_lower_bound() const {
    return pb.stop_when_straight && best_cost() <= lower_bound * (1.0 + 1e-9);
  }
  /// A path into the goal opening along its normal, for when sampling finds none: a robot
  /// nearly as wide as a doorway leaves a slot of a few centimetres to cross it in, which a
  /// sampler rarely lines up with (a 0.67 m base in a 0.9 m doorway: PlanFailed for 1 query
  /// in 12 at 1500 iterations). From the start straight to a point in front of the opening,
  /// then straight in; a start that lies in a doorway's slot itself (the previous
  /// subproblem's end) first leaves it in one of 16 directions. Empty when no such path is
  /// valid (the shortener straightens what is found).
  std::vector<map::Point> approach_path() const {
    if (!pb.goal_opening) return {};
    const map::Point &a = pb.goal_opening->a, &b = pb.goal_opening->b;
    const double dx = b.x() - a.x(), dy = b.y() - a.y(), len = std::hypot(dx, dy);
    if (len < 1e-12) return {};
    const map::Point c(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()));
    double nx = -dy / len, ny = dx / len;
    if (nx * (pb.start.x() - c.x()) + ny * (pb.start.y() - c.y()) < 0) nx = -nx, ny = -ny;
    const ob::SpaceInformationPtr& si = setup.si;
    const auto state = [&](const map::Point& p) {
      ob::ScopedState<> st(si->getStateSpace());
      st[0] = p.x();
      st[1] = p.y();
      return st;
    };
    const auto clear = [&](const map::Point& p, const map::Point& q) {
      return si->isValid(state(q).get()) && si->checkMotion(state(p).get(), state(q).get());
    };
    std::vector<map::Point> exits = {pb.start};
    for (double d : {pb.radius + 0.1, pb.radius + 0.3})
      for (int k = 0; k < 16; ++k)
        exits.emplace_back(pb.start.x() + d * std::cos(k * M_PI / 8),
                           pb.start.y() + d * std::sin(k * M_PI / 8));
    for (double d : {pb.radius + 0.1, pb.radius + 0.3, 2 * pb.radius + 0.3}) {
      const map::Point via(c.x() + nx * d, c.y() + ny * d);
      if (!clear(via, c)) continue;
      for (const map::Point& e : exits) {
        const bool from_start = boost::geometry::distance(e, pb.start) < 1e-12;
        if (from_start ? clear(pb.start, via) : clear(pb.start, e) && clear(e, via))
          return from_start ? std::vector<map::Point>{pb.start, via, c}
                            : std::vector<map::Point>{pb.start, e, via, c};
      }
    }
    return {};
  }
  const ompl::geometric::RRTstar* rrt = nullptr;
  const ompl::geometric::BITstar* bit = nullptr;
};

GeometricSolver::GeometricSolver(const map::GlobalMap& map, const GeometricProblem& pb)
    : impl_(std::make_unique<Impl>()) {
  if (!pb.region) throw std::invalid_argument("geometric problem without a planning region");
  if (!(pb.radius >= 0)) throw std::invalid_argument("robot radius must be >= 0");
  if (!(pb.time_budget > 0) && pb.iterations <= 0)
    throw std::invalid_argument("time budget must be > 0 s (or give an iteration count)");
  if (!(pb.wall_limit > 0)) throw std::invalid_argument("wall_limit must be > 0 s");
  const auto t0 = Clock::now();
  init_ompl();
  Impl& m = *impl_;
  m.out.made = t0;
  m.pb = pb;
  m.setup = make_space(map, pb.space());
  const ob::SpaceInformationPtr& si = m.setup.si;
  const ob::StateSpacePtr& space = si->getStateSpace();
  ob::ScopedState<> start(space), goal(space);
  start[0] = pb.start.x();
  start[1] = pb.start.y();
  // The goal's point nearest the start: the end of the straight line, the optimum's bound.
  m.nearest = pb.goal_opening
                  ? map::closest_on_segment(pb.start, pb.goal_opening->a, pb.goal_opening->b)
                  : pb.goal;
  m.lower_bound = std::hypot(m.nearest.x() - pb.start.x(), m.nearest.y() - pb.start.y());
  goal[0] = m.nearest.x();
  goal[1] = m.nearest.y();
  m.pdef = std::make_shared<ob::ProblemDefinition>(si);
  m.pdef->addStartState(start);
  if (pb.goal_opening) {
    // BIT* takes every goal sample into its graph at set-up: a few dozen points of the
    // opening, where RRT* may draw as many as it likes.
    const unsigned goal_samples = pb.planner == "bitstar" ? 32u : 1u << 20;
    m.pdef->setGoal(std::make_shared<OpeningGoal>(si, pb.goal_opening->a, pb.goal_opening->b,
                                                  pb.seed + 104729u, goal_samples));
  } else {
    m.pdef->setGoalState(goal);
  }
  m.pdef->setOptimizationObjective(
      std::make_shared<RegionPathLengthObjective>(si, *pb.region, m.setup.counter, pb.seed));
  GeometricResult& out = m.out;
  if (!si->isValid(start.get()) || !si->isValid(goal.get())) {
    // An endpoint without clearance: unsolvable, not a set-up error.
  } else if (pb.stop_when_straight && si->checkMotion(start.get(), goal.get())) {
    // The cheapest exact test first: a valid straight line to the goal's nearest point is
    // the optimum, found without sampling (and out of reach of RRT*'s goal bias when the
    // tree's nearest vertex to a doorway cannot see it).
    out.path = {pb.start, m.nearest};
    out.length = path_length(out.path);
    out.solved = out.straight = out.converged = true;
  } else {
    m.planner = make_planner(pb.planner, si, pb.seed);
    m.planner->setProblemDefinition(m.pdef);
    m.planner->setup();
    m.rrt = dynamic_cast<const ompl::geometric::RRTstar*>(m.planner.get());
    m.bit = dynamic_cast<const ompl::geometric::BITstar*>(m.planner.get());
  }
  m.collect();
  out.seconds = since(t0);
  if (out.solved) m.sample(out.length);  // the straight line
}

GeometricSolver::~GeometricSolver() = default;

const GeometricResult& GeometricSolver::result() const { return impl_->out; }

const GeometricResult& GeometricSolver::run(double seconds, bool until_solved) {
  Impl& m = *impl_;
  GeometricResult& out = m.out;
  if (!m.planner || out.converged) return out;
  const GeometricProblem& pb = m.pb;
  const auto t0 = Clock::now();
  auto stop_early = [&m, until_solved] {
    return m.at_lower_bound() || (until_solved && std::isfinite(m.best_cost()));
  };
  ob::PlannerStatus status;
  if (pb.iterations > 0) {
    // Counts evaluations of the condition (once per planner iteration); atomic because PRM*
    // evaluates it from its roadmap thread too.
    std::atomic<long> left{pb.iterations};
    std::atomic<bool> over_wall{false};
    auto wall_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(pb.wall_limit));
    if (pb.deadline && *pb.deadline < wall_deadline) wall_deadline = *pb.deadline;
    if (Clock::now() >= wall_deadline) {
      out.wall_limited = true;  // the query's time is spent: not one iteration more
      return out;
    }
    status = m.planner->solve(ob::PlannerTerminationCondition([&] {
      m.tick();
      if (left-- <= 0 || stop_early()) return true;
      // The clock is read once per 256 iterations: cheap, and still within a millisecond.
      if ((left & 255) == 0 && Clock::now() >= wall_deadline) over_wall = true;
      return over_wall.load();
    }));
    out.wall_limited = out.wall_limited || over_wall;
  } else {
    const auto deadline = Clock::now() + std::chrono::duration<double>(std::max(0.0, seconds));
    // The clock (a vDSO call, ~7% of a planning run in perf) is read on every fourth
    // evaluation of the condition only: iterations are tens of microseconds apart. Atomic:
    // PRM* evaluates the condition from its roadmap thread too.
    std::atomic<unsigned> calls{0};
    std::atomic<bool> over{false};
    status = m.planner->solve(ob::PlannerTerminationCondition([&] {
      m.tick();
      if (!over && (calls++ & 3u) == 0 && Clock::now() >= deadline) over = true;
      return over || stop_early();
    }));
  }
  ++out.runs;
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    const auto* path = m.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    std::vector<map::Point> pts;
    for (std::size_t k = 0; k < path->getStateCount(); ++k)
      pts.push_back(to_point(path->getState(k)));
    const double len = path_length(pts);
    if (!out.solved || len < out.length) {
      out.path = std::move(pts);
      out.length = len;
    }
    out.solved = true;
    out.converged = m.at_lower_bound();
  } else if (!out.solved) {
    if (std::vector<map::Point> pts = m.approach_path(); !pts.empty()) {
      out.length = path_length(pts);
      out.path = std::move(pts);
      out.solved = out.approached = true;
    }
  }
  m.collect();
  out.seconds += since(t0);
  m.sample(out.solved ? out.length : std::numeric_limits<double>::infinity());
  return out;
}

GeometricResult solve(const map::GlobalMap& map, const GeometricProblem& pb) {
  GeometricSolver solver(map, pb);
  return solver.run(pb.time_budget);
}

}  // namespace snav::geometric
