// S-Nav: semantic search, then the geometric planner in one of the paper's three modes.
#pragma once

#include <optional>
#include <set>

#include "snav/map/global_map.h"
#include "snav/semantic/semantic_graph.h"
#include "snav/planner/plan.h"
#include "snav/planner/planner_settings.h"
#include "snav/planner/subproblem_solver.h"

namespace snav::planner {

class SnavPlanner {
 public:
  /// Throws std::invalid_argument for bad settings.
  SnavPlanner(const map::GlobalMap& map, const PlannerSettings& settings);

  /// Plans from `start` to `goal`. Expected outcomes (NoRoute, PlanFailed) are statuses.
  /// In `sps` mode subproblems solved by an earlier call and unchanged since are reused.
  /// `effort` in (0, 1] scales the budget (time or iterations) of this query's geometric
  /// planning: a replan gets a share, the final optimisation makes up the quality.
  Plan plan(const semantic::Endpoint& start, const semantic::Endpoint& goal, double effort = 1);

  /// Semantic edits: cut a doorway or a room out of every later route. `irrt` has no
  /// semantic layer and plans on the map as built.
  void block_doorway(sgraph::Id id) { graph_.block_doorway(id); }
  void unblock_doorway(sgraph::Id id) { graph_.unblock_doorway(id); }
  void forbid_room(sgraph::Id id) { graph_.forbid_room(id); }

  const semantic::SemanticGraph& graph() const { return graph_; }
  const PlannerSettings& settings() const { return settings_; }

 private:
  /// The geometric planners' share of the time budget (the rest is the final optimisation's).
  double planning_budget(double effort) const;
  geometric::GeometricResult solve_whole(const map::Point& start, const map::Point& goal,
                                         const geometric::PlanningRegion& region,
                                         geometric::Validity validity,
                                         const geometric::PlanningRegion* valid_region,
                                         double effort, double budget) const;

  const map::GlobalMap& map_;
  PlannerSettings settings_;
  semantic::SemanticGraph graph_;
  SubproblemSolver solver_;
  // irrt's contour region of every room and open doorway, kept while the blocked doorways
  // stay the same (building it costs milliseconds on a large building).
  std::optional<geometric::PlanningRegion> free_space_;
  std::set<sgraph::Id> free_space_blocked_;
  geometric::Deadline query_deadline_;  // of the plan() running
};

}  // namespace snav::planner
