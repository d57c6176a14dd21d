#include "snav/planner/subproblem_solver.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

namespace snav::planner {

std::optional<geometric::GoalOpening> doorway_opening(const map::DoorwayPassage& door,
                                                      double clearance) {
  const double dx = door.mouth2.x() - door.mouth1.x(), dy = door.mouth2.y() - door.mouth1.y();
  const double len = std::hypot(dx, dy), half = 0.5 * door.width - clearance;
  if (!(len > 0) || !(half > 1e-3)) return std::nullopt;
  // Across the passage: perpendicular to the line from one mouth to the other.
  const double ux = -dy / len, uy = dx / len;
  const map::Point& c = door.center;
  return geometric::GoalOpening{map::Point(c.x() - half * ux, c.y() - half * uy),
                                map::Point(c.x() + half * ux, c.y() + half * uy)};
}

std::vector<Subproblem> split_route(const semantic::Route& route, const map::GlobalMap& map,
                                    const map::Point& start, const map::Point& goal,
                                    double opening_clearance) {
  std::vector<Subproblem> out;
  if (!route.found()) return out;
  map::Point from = start;
  for (std::size_t k = 0; k < route.rooms.size(); ++k) {
    Subproblem p;
    p.room = route.rooms[k];
    p.start = from;
    if (k > 0) {
      p.doorways.push_back(route.doorways[k - 1]);
      p.entry = route.doorways[k - 1];
    }
    if (k < route.doorways.size()) {
      p.doorways.push_back(route.doorways[k]);
      p.exit = route.doorways[k];
      const map::DoorwayPassage& door = *map.doorway(route.doorways[k]);
      p.goal = door.center;
      if (opening_clearance >= 0) p.goal_opening = doorway_opening(door, opening_clearance);
    } else {
      p.goal = goal;
    }
    from = p.goal;
    out.push_back(p);
  }
  return out;
}

SubproblemSolver::SubproblemSolver(const map::GlobalMap& map, const PlannerSettings& settings)
    : map_(map), settings_(settings) {}

SubproblemSolver::Key SubproblemSolver::key_of(const Subproblem& p,
                                               const std::set<sgraph::Id>& blocked) const {
  // A blocked doorway of the room changes its walls: the subproblem is a new one.
  std::vector<sgraph::Id> shut;
  for (sgraph::Id d : blocked) {
    const map::DoorwayPassage* dp = map_.doorway(d);
    if (dp && (dp->room1_id == p.room || dp->room2_id == p.room)) shut.push_back(d);
  }
  // Entered by a doorway: where on its opening does not matter (a kept path is joined to
  // the new crossing along the opening), so the key is the doorway, not the point.
  const bool by_door = p.entry.has_value();
  return {p.room,
          by_door ? -1.0 : p.start.x(),
          by_door ? static_cast<double>(*p.entry) : p.start.y(),
          p.goal.x(),
          p.goal.y(),
          p.goal_opening.has_value(),
          shut};
}

geometric::PlanningRegion SubproblemSolver::region_of(const Subproblem& p,
                                                      const std::set<sgraph::Id>& blocked) const {
  return geometric::PlanningRegion::from_map(map_, {p.room}, p.doorways,
                                             settings_.robot_radius + 0.1, blocked);
}

geometric::GeometricProblem SubproblemSolver::problem_of(const Subproblem& p,
                                                         const geometric::PlanningRegion& region,
                                                         double budget, std::uint32_t seed,
                                                         double effort) const {
  geometric::GeometricProblem gp = geometric_problem(settings_, p.start, p.goal, region,
                                                     geometric::Validity::Region, budget, seed);
  gp.goal_opening = p.goal_opening;
  gp.iterations = scaled_iterations(settings_.iterations, effort);
  gp.deadline = deadline_;
  return gp;
}

geometric::GeometricResult SubproblemSolver::solve_one(const Subproblem& p, double budget,
                                                       std::uint32_t seed,
                                                       const std::set<sgraph::Id>& blocked,
                                                       double effort) const {
  const geometric::PlanningRegion region = region_of(p, blocked);
  return geometric::solve(map_, problem_of(p, region, budget, seed, effort));
}

std::vector<SubproblemResult> SubproblemSolver::solve(const std::vector<Subproblem>& problems,
                                                      double budget,
                                                      const std::set<sgraph::Id>& blocked,
                                                      double effort, double path_budget,
                                                      const geometric::Deadline& deadline) {
  deadline_ = deadline;
  std::vector<SubproblemResult> out(problems.size());
  if (path_budget <= 0) path_budget = budget;
  // Seeds follow the subproblem, not its position in the route, so a re-solved plan is
  // reproducible whatever was reused.
  auto seed_of = [&](const Subproblem& p) {
    return static_cast<std::uint32_t>(
        settings_.seed * 2654435761u + static_cast<std::uint32_t>(p.room) * 40503u +
        static_cast<std::uint32_t>(std::llround(p.start.x() * 1000) * 31 +
                                   std::llround(p.goal.y() * 1000)));
  };
  // A kept result for the same subproblem, if any.
  auto reuse = [&](std::size_t k) {
    out[k].problem = problems[k];
    if (k > 0 && settings_.schedule == Schedule::Sequential && out[k - 1].result.solved)
      out[k].problem.start = out[k - 1].result.path.back();  // where the last one crossed
    auto it = cache_.find(key_of(out[k].problem, blocked));
    if (it == cache_.end()) return false;
    out[k].result = it->second;
    out[k].reused = true;
    // Kept from a plan that crossed the entry doorway elsewhere: join the new crossing to
    // the old one along the opening (both lie on it, so the step is valid).
    std::vector<map::Point>& path = out[k].result.path;
    if (!path.empty() && !boost::geometry::equals(path.front(), out[k].problem.start)) {
      path.insert(path.begin(), out[k].problem.start);
      out[k].result.length = geometric::path_length(path);
    }
    return true;
  };
  auto keep = [&](std::size_t k) {
    if (out[k].result.solved) cache_[key_of(out[k].problem, blocked)] = out[k].result;
  };
  const std::size_t n = problems.size();
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto left = [&](double seconds) {
    return seconds - std::chrono::duration<double>(Clock::now() - t0).count();
  };
  if (settings_.schedule == Schedule::Sequential && settings_.iterations <= 0 &&
      settings_.carry_budget) {
    // Time-bounded, in route order: each subproblem plans for its fair share of the time left
    // (what the ones before did not need carries over) and, if it has no path by then, on to
    // its first path, for up to half of what is left of `path_budget` (all of it for the
    // last): one hard subproblem may take many shares and the ones after it still get the
    // other half. The next starts where this one's path crosses; time left at the end goes to
    // the final optimisation. (Equal shares fixed up front starved long routes: one hard
    // subproblem overran its share and the last ones got a tenth of a millisecond each.)
    for (std::size_t k = 0; k < n; ++k) {
      if (reuse(k)) continue;
      std::unique_ptr<geometric::PlanningRegion> region;
      std::unique_ptr<geometric::GeometricSolver> solver;
      auto start_solver = [&](std::uint32_t seed) {
        solver.reset();  // it points into the region
        region = std::make_unique<geometric::PlanningRegion>(region_of(out[k].problem, blocked));
        solver = std::make_unique<geometric::GeometricSolver>(
            map_, problem_of(out[k].problem, *region, budget, seed, effort));
      };
      auto solved = [&] { return solver->result().solved; };
      auto first_path = [&](double until) {
        solver->run(k + 1 < n ? 0.5 * left(until) : left(until), true);
      };
      start_solver(seed_of(out[k].problem));
      if (!solved()) solver->run(left(budget) / static_cast<double>(n - k));
      if (!solved()) first_path(path_budget);
      // A reduced effort must not cost a path: what it could not solve gets the full one.
      if (!solved() && effort < 1) first_path(path_budget / effort);
      // Another seed once: RRT*'s goal bias can be stuck on one vertex.
      if (!solved() && left(path_budget / effort) > 1e-3) {
        start_solver(seed_of(out[k].problem) + 1);
        first_path(path_budget / effort);
      }
      out[k].result = solver->result();
      keep(k);
    }
    return out;
  }
  if (settings_.schedule == Schedule::Sequential) {
    // The paper's protocol: the query's budget (or iteration bound) divided equally.
    for (std::size_t k = 0; k < n; ++k) {
      if (reuse(k)) continue;
      const double each = budget / static_cast<double>(n);
      out[k].result = solve_one(out[k].problem, each, seed_of(out[k].problem), blocked, effort);
      // A reduced effort must not cost a path: what it could not solve gets the full one.
      if (!out[k].result.solved && effort < 1)
        out[k].result =
            solve_one(out[k].problem, each / effort, seed_of(out[k].problem), blocked, 1.0);
      keep(k);
    }
    return out;
  }
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < n; ++k)
    if (!reuse(k)) todo.push_back(k);
  if (todo.empty()) return out;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::min<std::size_t>(settings_.threads > 0 ? settings_.threads : hw, todo.size());
  // Each worker runs ceil(n / workers) subproblems one after another within the wall budget.
  const double each = budget / std::ceil(double(todo.size()) / double(workers));
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < todo.size(); i = next++) {
        const std::size_t k = todo[i];
        out[k].result = solve_one(out[k].problem, each, seed_of(out[k].problem), blocked, effort);
      }
    });
  for (auto& t : pool) t.join();
  for (std::size_t k : todo) keep(k);
  return out;
}

}  // namespace snav::planner
