// The plug point for whatever steers a run from what the robot senses (Nav2's behaviour
// tree above its controller): it sees every lidar scan and may hand the tracker a new path,
// or stop the robot with a status. It never reads the world's hidden state.
#pragma once

#include <string>
#include <vector>

#include "snav/map/geometry.h"
#include "snav/sim/lidar.h"
#include "snav/sim/regulation_functions.h"
#include "snav/sim/run_status.h"

namespace snav::sim {

struct NavDecision {
  enum class Kind { Continue, NewPath, Stop };
  Kind kind = Kind::Continue;
  std::vector<map::Point> path;                // NewPath: from the robot's position to the goal
  RunStatus stop_status = RunStatus::NoRoute;  // Stop: why (NoRoute, PlanFailed)
  std::string message;
};

class Navigator {
 public:
  virtual ~Navigator() = default;
  /// Whether the next scan is of any use at `pose` (casting rays costs; a navigator that
  /// knows nothing is in sight may skip them).
  virtual bool wants_scan(const Pose2& pose) {
    (void)pose;
    return true;
  }
  /// Each scan, with the robot's axle pose at the scan's time.
  virtual NavDecision on_scan(const LidarScan& scan, const Pose2& pose) = 0;
  /// The robot made no progress and has backed off: a new path from `pose` (at simulated
  /// `time`), or Continue to take up the old one again, or Stop. By default: Continue.
  virtual NavDecision on_stuck(const Pose2& pose, double time) {
    (void)pose;
    (void)time;
    return {};
  }
};

}  // namespace snav::sim
