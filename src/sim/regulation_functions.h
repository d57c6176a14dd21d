// The maths of path tracking, as free functions testable without MuJoCo (after Nav2's
// regulated pure pursuit, regulation_functions.hpp).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "map/geometry.h"

namespace snav::sim {

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

/// Index of the path segment nearest to `p`, searching from `from` onwards (progress
/// along the path never goes back). Returns the segment index k (segment k..k+1).
std::size_t nearest_segment(const std::vector<map::Point>& path, const map::Point& p,
                            std::size_t from);
/// Distance from `p` to the nearest segment of the whole path (cross-track error).
double cross_track_error(const std::vector<map::Point>& path, const map::Point& p);
/// The point at arc length `lookahead` ahead of the projection of `p` on segment `seg`,
/// clamped to the path's end.
map::Point lookahead_point(const std::vector<map::Point>& path, const map::Point& p,
                           std::size_t seg, double lookahead);
/// Pure pursuit curvature towards `target` from `pose`: 2 y / (x^2 + y^2) in the robot frame.
double pursuit_curvature(const Pose2& pose, const map::Point& target);
/// Heading error towards `target`, in (-pi, pi].
double heading_error(const Pose2& pose, const map::Point& target);
/// Regulated speed: v_max, slowed on tight turns (radius 1/|k| below min_radius) and near
/// the goal (within approach_distance, linearly, but not below v_min).
double regulated_speed(double v_max, double curvature, double min_radius, double distance_to_goal,
                       double approach_distance, double v_min);
/// Moves `current` towards `target` by at most `max_rate * dt`.
double rate_limit(double current, double target, double max_rate, double dt);
/// Wheel angular speeds (left, right) for body speeds v (m/s) and w (rad/s).
std::pair<double, double> wheel_speeds(double v, double w, double separation, double radius);

}  // namespace snav::sim
