// How a physics-in-the-loop run ended: expected outcomes, not errors (OMPL's PlannerStatus,
// Nav2's error codes).
#pragma once

namespace snav::sim {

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
  SimUnstable
};
const char* to_string(RunStatus s);

}  // namespace snav::sim
