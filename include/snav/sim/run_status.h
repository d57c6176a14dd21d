// How a physics-in-the-loop run ended: expected outcomes, not errors (OMPL's PlannerStatus,
// Nav2's error codes).
#pragma once

namespace snav::sim {

/// PathSkipped: the controller stopped at the goal without driving the whole path (it left
/// out a stretch, or drove under half the path's length), by the rollout's own count.
/// Slipping and Stalled: the robot could not follow its commands (its wheels spun on the
/// floor, or its motors could not turn them), diagnosed from wheel odometry and the body's
/// motion before the run would have timed out.
enum class RunStatus {
  Success,
  Collision,
  Timeout,
  Stuck,
  Slipping,
  Stalled,
  PlanFailed,
  NoRoute,
  SimUnstable,
  PathSkipped
};
/// Every status, in declaration order.
inline constexpr RunStatus kRunStatuses[] = {
    RunStatus::Success,     RunStatus::Collision,  RunStatus::Timeout,    RunStatus::Stuck,
    RunStatus::Slipping,    RunStatus::Stalled,    RunStatus::PlanFailed, RunStatus::NoRoute,
    RunStatus::SimUnstable, RunStatus::PathSkipped};
const char* to_string(RunStatus s);

}  // namespace snav::sim
