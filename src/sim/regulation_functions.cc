#include "snav/sim/regulation_functions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snav::sim {

namespace {
double seg_distance2(const map::Point& a, const map::Point& b, const map::Point& p,
                     double* t_out = nullptr) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double l2 = dx * dx + dy * dy;
  const double t =
      l2 > 0 ? std::clamp(((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / l2, 0.0, 1.0) : 0.0;
  if (t_out) *t_out = t;
  const double ex = a.x() + t * dx - p.x(), ey = a.y() + t * dy - p.y();
  return ex * ex + ey * ey;
}
}  // namespace

PathPlace nearest_place(const std::vector<map::Point>& path, const map::Point& p,
                        const PathPlace& from, double window) {
  if (path.size() < 2) return {};
  PathPlace start{std::min(from.seg, path.size() - 2), std::clamp(from.t, 0.0, 1.0)};
  if (from.seg > path.size() - 2) start.t = 1;
  PathPlace best = start;
  double best_d = std::numeric_limits<double>::infinity();
  double ahead = 0;  // path from `start` to the start of segment k
  for (std::size_t k = start.seg; k + 1 < path.size(); ++k) {
    if (k > start.seg && ahead > window) break;
    const double len = boost::geometry::distance(path[k], path[k + 1]);
    const double t0 = k == start.seg ? start.t : 0.0;
    // The nearest point of the part [t0, t1] of the segment that the window reaches.
    const double t1 = len > 0 ? std::min(1.0, t0 + std::max(0.0, window - ahead) / len) : 1.0;
    double t = 0;
    seg_distance2(path[k], path[k + 1], p, &t);
    t = std::clamp(t, t0, t1);
    const double ex = path[k].x() + t * (path[k + 1].x() - path[k].x()) - p.x();
    const double ey = path[k].y() + t * (path[k + 1].y() - path[k].y()) - p.y();
    // Nearer by more than rounding: stretches that lie on one another (a path that turns
    // back along itself) are equally near, and the earlier one is where the robot is.
    const double d = std::sqrt(ex * ex + ey * ey);
    if (d < best_d - 1e-9) {
      best_d = d;
      best = {k, t};
    }
    ahead += (1 - t0) * len;
  }
  return best;
}

double distance_to_cusp(const std::vector<map::Point>& path, const PathPlace& place, double angle,
                        std::size_t* vertex) {
  if (path.size() < 3) return std::numeric_limits<double>::infinity();
  const std::size_t k0 = std::min(place.seg, path.size() - 2);
  const double cos_limit = std::cos(angle);
  double ahead =
      (1 - std::clamp(place.t, 0.0, 1.0)) * boost::geometry::distance(path[k0], path[k0 + 1]);
  for (std::size_t k = k0 + 1; k + 1 < path.size(); ++k) {
    const double ax = path[k].x() - path[k - 1].x(), ay = path[k].y() - path[k - 1].y();
    const double bx = path[k + 1].x() - path[k].x(), by = path[k + 1].y() - path[k].y();
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    if (la > 0 && lb > 0 && (ax * bx + ay * by) / (la * lb) < cos_limit) {
      if (vertex) *vertex = k;
      return ahead;
    }
    ahead += lb;
  }
  return std::numeric_limits<double>::infinity();
}

double remaining_length(const std::vector<map::Point>& path, const PathPlace& at) {
  if (path.size() < 2) return 0;
  const std::size_t k0 = std::min(at.seg, path.size() - 2);
  const double t = at.seg > path.size() - 2 ? 1.0 : at.t;
  double left = (1 - t) * boost::geometry::distance(path[k0], path[k0 + 1]);
  for (std::size_t k = k0 + 1; k + 1 < path.size(); ++k)
    left += boost::geometry::distance(path[k], path[k + 1]);
  return left;
}

double cross_track_error(const std::vector<map::Point>& path, const map::Point& p) {
  if (path.size() < 2) return path.empty() ? 0.0 : boost::geometry::distance(path.front(), p);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    best = std::min(best, seg_distance2(path[k], path[k + 1], p));
  return std::sqrt(best);
}

map::Point lookahead_point(const std::vector<map::Point>& path, const map::Point& p,
                           std::size_t seg, double lookahead) {
  if (path.size() < 2) return path.empty() ? p : path.front();
  double t = 0;
  seg_distance2(path[seg], path[seg + 1], p, &t);
  map::Point from(path[seg].x() + t * (path[seg + 1].x() - path[seg].x()),
                  path[seg].y() + t * (path[seg + 1].y() - path[seg].y()));
  double left = lookahead;
  for (std::size_t k = seg; k + 1 < path.size(); ++k) {
    const map::Point& to = path[k + 1];
    const double len = boost::geometry::distance(from, to);
    if (len >= left && len > 0) {
      const double f = left / len;
      return map::Point(from.x() + f * (to.x() - from.x()), from.y() + f * (to.y() - from.y()));
    }
    left -= len;
    from = to;
  }
  return path.back();
}

double pursuit_curvature(const Pose2& pose, const map::Point& target) {
  const double dx = target.x() - pose.x, dy = target.y() - pose.y;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double x = c * dx + s * dy, y = -s * dx + c * dy;
  const double d2 = x * x + y * y;
  return d2 > 1e-12 ? 2.0 * y / d2 : 0.0;
}

double heading_error(const Pose2& pose, const map::Point& target) {
  const double e = std::atan2(target.y() - pose.y, target.x() - pose.x) - pose.yaw;
  return std::atan2(std::sin(e), std::cos(e));
}

double regulated_speed(double v_max, double curvature, double min_radius, double distance_to_goal,
                       double approach_distance, double v_min) {
  double v = v_max;
  const double k = std::abs(curvature);
  if (k > 1e-9 && 1.0 / k < min_radius) v *= (1.0 / k) / min_radius;
  if (distance_to_goal < approach_distance) v *= distance_to_goal / approach_distance;
  return std::max(v, std::min(v_min, v_max));
}

double path_bend_radius(const std::vector<map::Point>& path, const map::Point& p, std::size_t seg,
                        double span) {
  const map::Point a = lookahead_point(path, p, seg, 0);
  const map::Point b = lookahead_point(path, p, seg, 0.5 * span);
  const map::Point c = lookahead_point(path, p, seg, span);
  // Circumradius: |ab| |bc| |ca| / (4 area).
  const double ab = boost::geometry::distance(a, b), bc = boost::geometry::distance(b, c),
               ca = boost::geometry::distance(c, a);
  const double cross =
      (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());  // 2 area
  if (ab < 1e-9 || bc < 1e-9) return std::numeric_limits<double>::infinity();
  // In line: straight on, or a path that turns straight back (a hairpin: the tightest bend).
  if (std::abs(cross) < 1e-12)
    return ca < ab + bc - 1e-9 ? 0.0 : std::numeric_limits<double>::infinity();
  return ab * bc * ca / (2 * std::abs(cross));
}

double corner_lookahead(double radius, double cut) {
  if (!std::isfinite(radius)) return std::numeric_limits<double>::infinity();
  if (cut >= radius) return radius;
  return std::sqrt(std::max(0.0, 2 * radius * cut - cut * cut));
}

double proximity_speed(double v, double clearance, double slow_distance, double min_fraction) {
  if (slow_distance <= 0 || clearance >= slow_distance) return v;
  return v * std::clamp(clearance / slow_distance, min_fraction, 1.0);
}

double rate_limit(double current, double target, double max_rate, double dt) {
  const double step = max_rate * dt;
  return current + std::clamp(target - current, -step, step);
}

std::pair<double, double> wheel_speeds(double v, double w, double separation, double radius) {
  return {(v - 0.5 * w * separation) / radius, (v + 0.5 * w * separation) / radius};
}

}  // namespace snav::sim
