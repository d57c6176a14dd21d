#include "snav/subproblem_solver.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace snav::snav {

std::vector<Subproblem> split_route(const semantic::Route& route, const map::GlobalMap& map,
                                    const map::Point& start, const map::Point& goal) {
  std::vector<Subproblem> out;
  if (!route.found()) return out;
  map::Point from = start;
  for (std::size_t k = 0; k < route.rooms.size(); ++k) {
    Subproblem p;
    p.room = route.rooms[k];
    p.start = from;
    if (k > 0) p.doorways.push_back(route.doorways[k - 1]);
    if (k < route.doorways.size()) {
      p.doorways.push_back(route.doorways[k]);
      p.goal = map.doorway(route.doorways[k])->center;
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
  return {p.room, p.start.x(), p.start.y(), p.goal.x(), p.goal.y(), shut};
}

geometric::GeometricResult SubproblemSolver::solve_one(const Subproblem& p, double budget,
                                                       std::uint32_t seed,
                                                       const std::set<sgraph::Id>& blocked) const {
  const geometric::PlanningRegion region = geometric::PlanningRegion::from_map(
      map_, {p.room}, p.doorways, settings_.robot_radius + 0.1, blocked);
  return geometric::solve(map_, geometric_problem(settings_, p.start, p.goal, region,
                                                  geometric::Validity::Region, budget, seed));
}

std::vector<SubproblemResult> SubproblemSolver::solve(const std::vector<Subproblem>& problems,
                                                      double budget,
                                                      const std::set<sgraph::Id>& blocked) {
  std::vector<SubproblemResult> out(problems.size());
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    out[k].problem = problems[k];
    auto it = cache_.find(key_of(problems[k], blocked));
    if (it != cache_.end()) {
      out[k].result = it->second;
      out[k].reused = true;
    } else {
      todo.push_back(k);
    }
  }
  // Seeds follow the subproblem, not its position in the route, so a re-solved plan is
  // reproducible whatever was reused.
  auto seed_of = [&](const Subproblem& p) {
    return static_cast<std::uint32_t>(
        settings_.seed * 2654435761u + static_cast<std::uint32_t>(p.room) * 40503u +
        static_cast<std::uint32_t>(std::llround(p.start.x() * 1000) * 31 +
                                   std::llround(p.goal.y() * 1000)));
  };
  if (!todo.empty()) {
    if (settings_.schedule == Schedule::Sequential) {
      // The paper's protocol divides the query's budget equally; with carry_budget, what a
      // converged subproblem leaves over goes to the ones after it.
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t i = 0; i < todo.size(); ++i) {
        const std::size_t k = todo[i];
        double each = budget / static_cast<double>(problems.size());
        if (settings_.carry_budget) {
          const double spent =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double reused_share = budget / problems.size() * (problems.size() - todo.size());
          each = std::max(1e-4,
                          (budget - reused_share - spent) / static_cast<double>(todo.size() - i));
        }
        out[k].result = solve_one(problems[k], each, seed_of(problems[k]), blocked);
      }
    } else {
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
            out[k].result = solve_one(problems[k], each, seed_of(problems[k]), blocked);
          }
        });
      for (auto& t : pool) t.join();
    }
    for (std::size_t k : todo)
      if (out[k].result.solved) cache_[key_of(problems[k], blocked)] = out[k].result;
  }
  return out;
}

}  // namespace snav::snav
