#include "geometric/mesh_geometry.h"

#include <algorithm>
#include <cmath>

namespace snav::geometric {

int orientation(const map::Point& a, const map::Point& b, const map::Point& p) {
  const double c = cross(a, b, p);
  // |c| / |b - a| is the distance of p from the line; squared, no root on this hot path.
  const double dx = b.x() - a.x(), dy = b.y() - a.y(), l2 = dx * dx + dy * dy;
  if (l2 == 0 || c * c <= kPointTolerance * kPointTolerance * l2) return 0;
  return c > 0 ? 1 : -1;
}

bool same_point(const map::Point& a, const map::Point& b) {
  const double dx = a.x() - b.x(), dy = a.y() - b.y();
  return dx * dx + dy * dy <= kPointTolerance * kPointTolerance;
}

double distance(const map::Point& a, const map::Point& b) {
  // Not std::hypot: its care for overflow costs several times a square root, and building
  // coordinates are far from overflowing.
  const double dx = a.x() - b.x(), dy = a.y() - b.y();
  return std::sqrt(dx * dx + dy * dy);
}

map::Point line_meets_segment(const map::Point& r, const map::Point& p, const map::Point& a,
                              const map::Point& b) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double dx = p.x() - r.x(), dy = p.y() - r.y();
  const double denom = ex * dy - ey * dx;
  if (denom == 0) return a;  // parallel: never asked where it matters
  // a + t (b - a) lies on the line r + s (p - r).
  const double t = std::clamp(((r.x() - a.x()) * dy - (r.y() - a.y()) * dx) / denom, 0.0, 1.0);
  return map::Point(a.x() + t * ex, a.y() + t * ey);
}

map::Point reflect(const map::Point& p, const map::Point& a, const map::Point& b) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y(), l2 = ex * ex + ey * ey;
  if (l2 == 0) return p;
  const double t = ((p.x() - a.x()) * ex + (p.y() - a.y()) * ey) / l2;
  const double fx = a.x() + t * ex, fy = a.y() + t * ey;  // foot of the perpendicular
  return map::Point(2 * fx - p.x(), 2 * fy - p.y());
}

double distance_through(const map::Point& root, const map::Point& l, const map::Point& r,
                        const map::Point& goal) {
  if (same_point(root, l) || same_point(root, r)) return distance(root, goal);
  map::Point g = goal;
  const double side_root = cross(l, r, root), side_goal = cross(l, r, goal);
  if ((side_root > 0 && side_goal > 0) || (side_root < 0 && side_goal < 0)) g = reflect(goal, l, r);
  const double ex = r.x() - l.x(), ey = r.y() - l.y();
  const double dx = g.x() - root.x(), dy = g.y() - root.y();
  const double denom = ex * dy - ey * dx;
  const double via_l = distance(root, l) + distance(l, goal),
               via_r = distance(root, r) + distance(r, goal);
  if (denom * denom <= 1e-30 * (ex * ex + ey * ey) * (dx * dx + dy * dy))
    return std::min(via_l, via_r);  // root, goal and the interval on one line
  // l + t (r - l) on the line root -> g.
  const double t = ((root.x() - l.x()) * dy - (root.y() - l.y()) * dx) / denom;
  if (t < 0) return via_l;
  if (t > 1) return via_r;
  return distance(root, g);
}

}  // namespace snav::geometric
