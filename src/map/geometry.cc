#include "map/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snav::map {

std::vector<Segment> boundary_segments(const MultiPolygon& mp) {
  std::vector<Segment> out;
  auto add = [&](const Polygon::ring_type& ring) {
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) out.emplace_back(ring[k], ring[k + 1]);
  };
  for (const Polygon& p : mp) {
    add(p.outer());
    for (const auto& in : p.inners()) add(in);
  }
  return out;
}

Point closest_on_segment(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y(), l2 = dx * dx + dy * dy;
  if (l2 <= 0) return a;
  const double t = std::clamp(((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / l2, 0.0, 1.0);
  return Point(a.x() + t * dx, a.y() + t * dy);
}

Polygon square(double cx, double cy, double r) {
  Polygon p;
  bg::append(p.outer(), Point(cx - r, cy - r));
  bg::append(p.outer(), Point(cx - r, cy + r));
  bg::append(p.outer(), Point(cx + r, cy + r));
  bg::append(p.outer(), Point(cx + r, cy - r));
  bg::append(p.outer(), Point(cx - r, cy - r));
  return p;
}

Polygon clip_to_half_plane(const Polygon& poly, const HalfPlane& h) {
  const double n = std::hypot(h.nx, h.ny);
  const double ux = h.nx / n, uy = h.ny / n, c = h.c / n;
  // The quad standing for the half-plane is sized to the polygon: Boost.Geometry rescales
  // to an integer grid, so needlessly huge coordinates would cost precision.
  Box box;
  bg::envelope(poly, box);
  const double L = 2.0 * bg::distance(box.min_corner(), box.max_corner()) + 1.0;
  Point mid;
  bg::centroid(box, mid);
  const double s = ux * mid.x() + uy * mid.y() + c;    // signed distance of mid
  const Point p0(mid.x() - s * ux, mid.y() - s * uy);  // mid projected on the line
  const double tx = -uy, ty = ux;                      // along the line
  Polygon half;
  bg::append(half.outer(), Point(p0.x() + tx * L, p0.y() + ty * L));
  bg::append(half.outer(), Point(p0.x() - tx * L, p0.y() - ty * L));
  bg::append(half.outer(), Point(p0.x() - tx * L + ux * L, p0.y() - ty * L + uy * L));
  bg::append(half.outer(), Point(p0.x() + tx * L + ux * L, p0.y() + ty * L + uy * L));
  bg::append(half.outer(), Point(p0.x() + tx * L, p0.y() + ty * L));
  bg::correct(half);
  std::vector<Polygon> out;
  bg::intersection(poly, half, out);
  if (out.empty()) return {};
  // A convex input clipped by a half-plane stays one convex piece.
  return out.front();
}

double convex_min_width(const Polygon& poly) {
  const auto& ring = poly.outer();
  if (ring.size() < 4) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
    const double ex = ring[k + 1].x() - ring[k].x(), ey = ring[k + 1].y() - ring[k].y();
    const double len = std::hypot(ex, ey);
    if (len < 1e-12) continue;
    double far = 0;  // farthest vertex from this edge's line
    for (const Point& q : ring)
      far = std::max(far, std::abs(ex * (q.y() - ring[k].y()) - ey * (q.x() - ring[k].x())) / len);
    best = std::min(best, far);
  }
  return std::isfinite(best) ? best : 0.0;
}

}  // namespace snav::map
