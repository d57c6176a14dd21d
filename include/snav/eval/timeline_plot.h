// A run over time, for the report's failed cases: measured speed and clearance against
// simulated time, as one SVG of two panels.
#pragma once

#include <string>

#include "snav/sim/rollout.h"

namespace snav::eval {

/// Speed (m/s, with the run's top speed dashed) and clearance of the footprint (m, with 0
/// dashed: below it the robot is inside a wall) over the run's simulated time; contact
/// onsets marked in both panels. An empty run draws its axes only.
std::string timeline_svg(const sim::RunResult& run, const std::string& title);

}  // namespace snav::eval
