// The Subproblem Solver (paper §3.2): splits a semantic route into per-room subproblems,
// solves them with the geometric planner (sequentially with the budget divided equally, or
// in parallel on a thread pool), and keeps their results so that after a doorway is blocked
// only the subproblems that changed are solved again.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "snav/geometric/planning_region.h"
#include "snav/map/global_map.h"
#include "snav/planner/plan.h"
#include "snav/planner/planner_settings.h"

namespace snav::planner {

/// Eq. 3: p_s -> d_k via R_s, d_k -> d_k+1 via R_i+1, ..., d_k+n -> p_g via R_g. A route
/// inside one room gives one subproblem. With `opening_clearance` >= 0 a subproblem that
/// ends at a doorway may end anywhere on its opening that keeps this clearance from the
/// jambs (where the opening is too narrow for it: at the centre).
std::vector<Subproblem> split_route(const semantic::Route& route, const map::GlobalMap& map,
                                    const map::Point& start, const map::Point& goal,
                                    double opening_clearance = -1);

/// The part of a doorway's opening (across the passage, through its centre) that keeps
/// `clearance` from both jambs; nullopt when the doorway is narrower than that.
std::optional<geometric::GoalOpening> doorway_opening(const map::DoorwayPassage& door,
                                                      double clearance);

class SubproblemSolver {
 public:
  SubproblemSolver(const map::GlobalMap& map, const PlannerSettings& settings);

  /// Solves every subproblem not already solved identically before (same room, start, goal
  /// and blocked doorways of that room); `budget` is the wall time from now on for all of
  /// them, set-up included. Results are in the order of `problems`. `effort` scales the
  /// iteration bound (a replan's share of the budget; `budget` is already scaled); a
  /// subproblem unsolved at a reduced effort is solved again at the full one. On the
  /// sequential schedule a subproblem starts where the one before it ended (on its doorway's
  /// opening); results say where. Time-bounded with carry_budget, each gets its fair share of
  /// the time left and, when it has no path by then, up to half of what is left for its first,
  /// counted against `path_budget` (from now on; 0: `budget`): a subproblem without a path may
  /// take the time the final optimisation would have had, since without it there is nothing
  /// to optimise. Iteration-bounded, `deadline` (when set) bounds them all in wall time.
  std::vector<SubproblemResult> solve(const std::vector<Subproblem>& problems, double budget,
                                      const std::set<sgraph::Id>& blocked, double effort = 1,
                                      double path_budget = 0,
                                      const geometric::Deadline& deadline = std::nullopt);

  /// Forgets every kept result.
  void clear() { cache_.clear(); }

 private:
  using Key = std::tuple<sgraph::Id, double, double, double, double, bool, std::vector<sgraph::Id>>;
  Key key_of(const Subproblem& p, const std::set<sgraph::Id>& blocked) const;
  geometric::PlanningRegion region_of(const Subproblem& p,
                                      const std::set<sgraph::Id>& blocked) const;
  geometric::GeometricProblem problem_of(const Subproblem& p,
                                         const geometric::PlanningRegion& region, double budget,
                                         std::uint32_t seed, double effort) const;
  geometric::GeometricResult solve_one(const Subproblem& p, double budget, std::uint32_t seed,
                                       const std::set<sgraph::Id>& blocked, double effort) const;

  const map::GlobalMap& map_;
  PlannerSettings settings_;
  std::map<Key, geometric::GeometricResult> cache_;
  geometric::Deadline deadline_;  // of the solve() running
};

}  // namespace snav::planner
