// How far off its path a robot strays under the tracker, measured by driving it, and the
// planning margin that follows from it: a plan keeps the margin beyond the robot's footprint,
// so a robot that tracks worse gets plans with more room, whatever robot it is.
#pragma once

#include "snav/sim/robot_model.h"
#include "snav/sim/rollout.h"

namespace snav::sim {

/// The least margin a plan keeps beyond the footprint, m.
inline constexpr double kDefaultMargin = 0.08;
/// The margin beyond the measured cross-track bound, m: the course cannot show every bend.
inline constexpr double kMarginReserve = 0.02;

struct TrackingBound {
  RunStatus status = RunStatus::Timeout;  // of the course drive (Success when it was driven)
  double xte_max = 0;                     // m, the largest cross-track error on the course
  double margin = kDefaultMargin;         // max(kDefaultMargin, xte_max + kMarginReserve)
};

/// Drives `robot` with `settings` (its tracker, loops and scene; its doors and lidar are
/// ignored) round a test course in an empty 10 m room: sharp corners of 90 and 141 degrees
/// and U-turns of the radius a plan wraps round a doorway's jamb (footprint + margin), the
/// bends a plan has. A robot that does not finish the course gets the default margin and its
/// status (the run's own result will say what it does).
TrackingBound measure_tracking_bound(const RobotModel& robot, const RunSettings& settings);

/// The radius a plan for `robot` is made with: its footprint plus `margin`.
double planning_radius(const RobotModel& robot, double margin);

}  // namespace snav::sim
