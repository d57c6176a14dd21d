#include "snav/harness/plan_overlays.h"

namespace snav::harness {

render::RenderOverlays plan_overlays(const planner::Plan& plan) {
  render::RenderOverlays ov;
  ov.path = plan.path;
  ov.route_rooms = plan.route.rooms;
  // Every subproblem but the last ends at a doorway's centre.
  for (std::size_t k = 0; k + 1 < plan.subproblems.size(); ++k)
    ov.subgoals.push_back(plan.subproblems[k].problem.goal);
  return ov;
}

}  // namespace snav::harness
