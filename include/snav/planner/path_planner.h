// The plug point for a planner other than S-Nav (OMPL's Planner, Nav2's GlobalPlanner): a
// map, a start, a goal and a budget in, a path out. The harness drives and judges its path
// as it does an S-Nav plan. GivenPath is one (a path from a file); examples/ has another,
// and the harness's tests swap one in.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "snav/map/global_map.h"
#include "snav/planner/plan.h"
#include "snav/semantic/endpoint.h"

namespace snav::planner {

struct PathRequest {
  const map::GlobalMap* map = nullptr;
  semantic::Endpoint start, goal;
  double radius = 0;       // the robot's planning radius (footprint and margin), m
  double time_budget = 1;  // s of wall time
  long iterations = 0;     // an iteration bound instead, where the planner has one (0: none)
  std::uint32_t seed = 1;
};

struct PlannedPath {
  PlanStatus status = PlanStatus::PlanFailed;
  std::vector<map::Point> path;  // from the start to the goal (Success)
  std::string message;           // why not, for the result
};

class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  /// The planner's name, the result's `mode`.
  virtual std::string name() const = 0;
  virtual PlannedPath plan(const PathRequest& request) = 0;
};

/// A path handed in whole (another planner's, from a file): planned already.
class GivenPath : public PathPlanner {
 public:
  explicit GivenPath(std::vector<map::Point> path) : path_(std::move(path)) {}
  std::string name() const override { return "path"; }
  PlannedPath plan(const PathRequest& request) override;

 private:
  std::vector<map::Point> path_;
};

/// A Plan of another planner's answer, as the harness reports and drives it: its path,
/// no semantic route and no subproblems; `seconds` the planner's wall time.
Plan plan_of(const PathRequest& request, const PlannedPath& answer, double seconds);

}  // namespace snav::planner
