// The rollout's own account of how much of a path the robot has driven, apart from the
// controller's: a controller that declares the goal reached after cutting out part of its
// path (or a tracker that skipped to a later stretch passing near the robot) is caught here.
#pragma once

#include <vector>

#include "snav/map/geometry.h"
#include "snav/sim/regulation_functions.h"

namespace snav::sim {

/// How near the robot must come to a cusp for its place to go past it, m: beyond a
/// controller's goal tolerance.
inline constexpr double kCuspReach = 0.15;

class PathProgress {
 public:
  /// `window`: how far along the path, m, the robot's place may move in one update (a robot
  /// moves a few centimetres a control step; a short window keeps a stretch of the path that
  /// folds back from being passed over).
  explicit PathProgress(double window = 0.5) : window_(window) {}

  /// Takes up `path` (a new plan from near the robot): the progress made along the path
  /// before stays counted.
  void start(const std::vector<map::Point>& path);
  /// The robot is at `p`: its place on the path moves forward (never back) to the nearest
  /// point within the window ahead.
  void update(const map::Point& p);

  /// Path left from the robot's place on it to the end, m.
  double remaining() const { return remaining_; }
  /// Path covered so far, m, over every path taken up.
  double covered() const { return done_before_ + (length_ - remaining_); }

 private:
  double window_;
  std::vector<map::Point> path_;
  PathPlace place_;
  double length_ = 0, remaining_ = 0, done_before_ = 0;
};

}  // namespace snav::sim
