// What S-Nav hands on: the semantic route, the subproblems and the joined path.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "snav/geometric/geometric_planner.h"
#include "snav/semantic/endpoint.h"
#include "snav/semantic/route.h"

namespace snav::planner {

enum class PlanStatus {
  Success,    // a collision-free path from start to goal
  NoRoute,    // the semantic layer found no way (blocked doorways, forbidden rooms)
  PlanFailed  // a route exists but the geometric planner found no path in the budget
};
const char* to_string(PlanStatus s);

/// One geometric subproblem (paper §3.2): from `start` to `goal` through `room`, allowed
/// to use the passages of `doorways` (those it starts or ends in).
struct Subproblem {
  map::Point start, goal;
  sgraph::Id room = 0;
  std::vector<sgraph::Id> doorways;
  /// The doorways it enters and leaves by; none: it starts at the query's start (or ends
  /// at its goal). A subproblem between two doorways is the same whatever the query.
  std::optional<sgraph::Id> entry, exit;
  /// When set, the subproblem may end anywhere on this part of its last doorway's opening
  /// (`goal` is then the doorway's centre, for reports).
  std::optional<geometric::GoalOpening> goal_opening;
};

struct SubproblemResult {
  Subproblem problem;
  geometric::GeometricResult result;
  bool reused = false;  // carried over from the previous plan, not solved again
};

struct Plan {
  PlanStatus status = PlanStatus::PlanFailed;
  semantic::Endpoint start, goal;
  semantic::Route route;
  std::vector<SubproblemResult> subproblems;  // one for irrt/sgraphs, one per room for sps
  std::vector<map::Point> raw_path;           // joined subproblem paths
  std::vector<map::Point> path;  // shortened across subproblem boundaries (= raw when off)
  double raw_length = 0, length = 0;
  long samples = 0;
  double semantic_seconds = 0, geometric_seconds = 0, shorten_seconds = 0, total_seconds = 0;
  // Of the subproblems: planned by this call, taken over from an earlier plan unchanged, and
  // solved (a path, planned or taken over): solved == subproblems.size() on Success.
  int planned_subproblems = 0, reused_subproblems = 0, solved_subproblems = 0;
  std::vector<geometric::ProgressSample> progress;  // plan_progress of the subproblems
};

/// Best total cost over time, `seconds` since `start` (the query's start): at each moment
/// a subproblem's best cost changed, the sum of every subproblem's best length then,
/// infinite until each has a path; the iterations are summed too. A subproblem taken over
/// from an earlier plan counts with its length from time 0. The solvers' samples carry
/// their own clock, so this holds for subproblems solved one after another and in
/// parallel alike. It is the joined raw path's cost: shortening comes after.
std::vector<geometric::ProgressSample> plan_progress(const std::vector<SubproblemResult>& subs,
                                                     std::chrono::steady_clock::time_point start);

}  // namespace snav::planner
