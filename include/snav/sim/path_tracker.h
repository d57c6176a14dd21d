// Regulated pure pursuit: turns a path into body velocities for a differential drive.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "snav/sim/regulation_functions.h"

namespace snav::sim {

struct TrackerSettings {
  static constexpr double kDefaultMaxSpeed = 0.5;  // m/s
  /// m/s; 0 (the default): the robot's top speed, at most kDefaultMaxSpeed (fit_tracker).
  double max_speed = 0;
  double min_speed = 0.05;         // m/s, the least speed while tracking (not at the goal)
  double max_turn_rate = 2.0;      // rad/s
  double max_accel = 0.5;          // m/s^2 (gentle; fit_tracker lowers it to the grip)
  double max_turn_accel = 2.0;     // rad/s^2
  double lookahead = 0.4;          // m, at speed
  double min_lookahead = 0.25;     // m, from rest: the lookahead scales with speed between
  double lookahead_time = 0.8;     // s of travel at the current speed (Nav2's velocity-scaled)
  double min_turn_radius = 0.5;    // m: slower below it
  double approach_distance = 0.6;  // m: slow down this close to the goal
  double goal_tolerance = 0.1;     // m, and the goal counts only with the path's end this near
  /// How far along the path, m, the tracker looks for the robot's place on it (Nav2's
  /// max_robot_pose_search_dist): a later stretch that passes near the robot further on is
  /// not taken up, so a path is driven whole, in order.
  double search_distance = 1.0;
  /// A vertex where the path turns by more than this, rad, is a cusp: the path doubles back
  /// there. The lookahead stops at it and the robot slows as for the goal, reaches it,
  /// then turns on the spot (Nav2's cusp handling); sharper bends than any a plan has.
  double cusp_angle = kCuspAngle;
  double rotate_in_place = 1.0;  // rad: turn on the spot when the heading error is larger
  /// The most the tracker may cut inside a bend, m: the lookahead shortens (and the speed
  /// with it) where the path bends, so that a corner is taken within half the default
  /// planning margin.
  double corner_cut = 0.04;
  double min_corner_lookahead = 0.1;  // m, the shortest lookahead a bend may ask for
  /// Slower near obstacles (Nav2's proximity heuristic): below `slow_distance` of clearance
  /// beyond the footprint the speed scales with the clearance, to `slow_fraction` of it.
  double slow_distance = 0.15;
  double slow_fraction = 0.6;

  void validate() const;  // throws std::invalid_argument
};

struct VelocityCommand {
  double v = 0, w = 0;
  bool at_goal = false;
};

class PathTracker {
 public:
  PathTracker(std::vector<map::Point> path, const TrackerSettings& settings);

  /// The command for the robot at `pose`, `dt` seconds after the last one; `clearance`:
  /// the distance from the robot's footprint to the nearest obstacle there, m.
  VelocityCommand update(const Pose2& pose, double dt,
                         double clearance = std::numeric_limits<double>::infinity());
  const std::vector<map::Point>& path() const { return path_; }
  /// Follows `path` from now on: first brakes to a stop along the old one (within the
  /// acceleration limits), goes back to the new path's start the way it came, turning on
  /// the spot to face it first, then follows the new path.
  void replace_path(std::vector<map::Point> path);
  /// Takes up the path again from its nearest point to `pose` (after a recovery moved the
  /// robot): turns on the spot to face it before rolling.
  void realign(const Pose2& pose);

 private:
  /// The lookahead and the speed a bend `ahead` metres on allows.
  std::pair<double, double> bend_limits(const map::Point& here, double ahead, double span) const;

  std::vector<map::Point> path_;
  TrackerSettings s_;
  PathPlace place_;  // the robot's progress along path_
  double v_ = 0, w_ = 0;
  bool brake_first_ = false, align_first_ = false;
};

}  // namespace snav::sim
