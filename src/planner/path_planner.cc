#include "snav/planner/path_planner.h"

#include <algorithm>
#include <cmath>

#include "snav/geometric/geometric_planner.h"

namespace snav::planner {

PlannedPath GivenPath::plan(const PathRequest& request) {
  (void)request;
  PlannedPath out;
  out.status = path_.empty() ? PlanStatus::PlanFailed : PlanStatus::Success;
  out.path = path_;
  if (path_.empty()) out.message = "the given path is empty";
  return out;
}

Plan plan_of(const PathRequest& request, const PlannedPath& answer, double seconds) {
  Plan p;
  p.status = answer.status;
  p.start = request.start;
  p.goal = request.goal;
  const bool finite = std::all_of(answer.path.begin(), answer.path.end(), [](const map::Point& q) {
    return std::isfinite(q.x()) && std::isfinite(q.y());
  });
  // A planner's Success without a drivable path is its failure, not the user's input.
  if (answer.status == PlanStatus::Success && (answer.path.empty() || !finite))
    p.status = PlanStatus::PlanFailed;
  if (p.status == PlanStatus::Success) {
    p.path = p.raw_path = answer.path;
    p.length = p.raw_length = geometric::path_length(answer.path);
  }
  p.geometric_seconds = p.total_seconds = seconds;
  return p;
}

}  // namespace snav::planner
