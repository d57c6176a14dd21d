// The maths of path tracking, as free functions testable without MuJoCo (after Nav2's
// regulated pure pursuit, regulation_functions.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "snav/map/geometry.h"

namespace snav::sim {

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

/// A place on a path: the fraction `t` in [0, 1] along segment `seg` (path[seg]..path[seg+1]).
struct PathPlace {
  std::size_t seg = 0;
  double t = 0;
};
/// The place on the path nearest to `p` among those at or after `from` and at most `window`
/// metres of path after it (Nav2's max_robot_pose_search_dist): progress along the path
/// never goes back, and a later stretch that happens to pass near `p` is not taken up; a
/// path that turns back on itself is followed out to its turn and back. Of two places
/// equally near (stretches of the path over one another) the earlier is kept.
PathPlace nearest_place(const std::vector<map::Point>& path, const map::Point& p,
                        const PathPlace& from,
                        double window = std::numeric_limits<double>::infinity());
/// A vertex where a path turns by more than this, rad, is a cusp: sharper than any bend a
/// plan has (the tracking course's sharpest is 141 degrees).
inline constexpr double kCuspAngle = 150 * M_PI / 180;
/// The length of path from `place` to the next cusp ahead of it: a vertex where the path
/// turns by more than `angle` (rad), doubling back, so that the robot must stop there and
/// turn on the spot (Nav2's regulated pure pursuit stops its lookahead at a cusp). The
/// cusp's index goes to `vertex`. Infinity when there is none.
double distance_to_cusp(const std::vector<map::Point>& path, const PathPlace& place, double angle,
                        std::size_t* vertex = nullptr);
/// The length of path from `place` to the path's end.
double remaining_length(const std::vector<map::Point>& path, const PathPlace& place);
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
/// Radius of the path's bend over the `span` metres ahead of the projection of `p` on segment
/// `seg`: the circle through the projection and the points span/2 and span further on
/// (infinite on a straight stretch or at the path's end).
double path_bend_radius(const std::vector<map::Point>& path, const map::Point& p, std::size_t seg,
                        double span);
/// The longest lookahead that cuts at most `cut` metres inside a bend of radius `radius`:
/// pure pursuit on a circle of radius R with lookahead L settles on the circle of radius
/// sqrt(R^2 - L^2), so L <= sqrt(2 R cut - cut^2).
double corner_lookahead(double radius, double cut);
/// Regulated speed near obstacles (Nav2's proximity heuristic): `v` scaled by clearance /
/// `slow_distance` when the clearance beyond the footprint is below it, but not below
/// `min_fraction` of `v`.
double proximity_speed(double v, double clearance, double slow_distance, double min_fraction);
/// Moves `current` towards `target` by at most `max_rate * dt`.
double rate_limit(double current, double target, double max_rate, double dt);
/// Wheel angular speeds (left, right) for body speeds v (m/s) and w (rad/s).
std::pair<double, double> wheel_speeds(double v, double w, double separation, double radius);

}  // namespace snav::sim
