// Regulated pure pursuit: turns a path into body velocities for a differential drive.
#pragma once

#include <vector>

#include "sim/regulation_functions.h"

namespace snav::sim {

struct TrackerSettings {
  double max_speed = 0.5;          // m/s
  double min_speed = 0.05;         // m/s, the least speed while tracking (not at the goal)
  double max_turn_rate = 2.0;      // rad/s
  double max_accel = 0.5;          // m/s^2 (gentle: a TurtleBot3 tips at 1 m/s^2)
  double max_turn_accel = 2.0;     // rad/s^2
  double lookahead = 0.4;          // m, at speed
  double min_lookahead = 0.25;     // m, from rest: the lookahead scales with speed between
  double lookahead_time = 0.8;     // s of travel at the current speed (Nav2's velocity-scaled)
  double min_turn_radius = 0.5;    // m: slower below it
  double approach_distance = 0.6;  // m: slow down this close to the goal
  double goal_tolerance = 0.1;     // m
  double rotate_in_place = 1.0;    // rad: turn on the spot when the heading error is larger

  void validate() const;  // throws std::invalid_argument
};

struct VelocityCommand {
  double v = 0, w = 0;
  bool at_goal = false;
};

class PathTracker {
 public:
  PathTracker(std::vector<map::Point> path, const TrackerSettings& settings);

  /// The command for the robot at `pose`, `dt` seconds after the last one.
  VelocityCommand update(const Pose2& pose, double dt);
  const std::vector<map::Point>& path() const { return path_; }
  /// Follows `path` from now on: first brakes to a stop along the old one (within the
  /// acceleration limits), goes back to the new path's start the way it came, turning on
  /// the spot to face it first, then follows the new path.
  void replace_path(std::vector<map::Point> path);

 private:
  std::vector<map::Point> path_;
  TrackerSettings s_;
  std::size_t seg_ = 0;
  double v_ = 0, w_ = 0;
  bool brake_first_ = false, align_first_ = false;
};

}  // namespace snav::sim
