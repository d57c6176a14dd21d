// How a physics-in-the-loop run ended: expected outcomes, not errors (OMPL's PlannerStatus,
// Nav2's error codes).
#pragma once

namespace snav::sim {

enum class RunStatus { Success, Collision, Timeout, Stuck, PlanFailed, NoRoute, SimUnstable };
const char* to_string(RunStatus s);

}  // namespace snav::sim
