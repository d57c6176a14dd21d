#include "map/geometry.h"

#include <cmath>

namespace snav::map {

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
  const double s = ux * mid.x() + uy * mid.y() + c;        // signed distance of mid
  const Point p0(mid.x() - s * ux, mid.y() - s * uy);      // mid projected on the line
  const double tx = -uy, ty = ux;                           // along the line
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

double sliver_width(const Polygon& poly) {
  const double per = bg::perimeter(poly);
  return per > 0 ? 2.0 * std::abs(bg::area(poly)) / per : 0.0;
}

}  // namespace snav::map
