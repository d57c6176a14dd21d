#include "snav/map/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace snav::map {

namespace {
// Interleaves the bits of two 32-bit cell indices: the position along a Z-order curve.
std::uint64_t z_order(std::uint32_t a, std::uint32_t b) {
  std::uint64_t z = 0;
  for (int i = 0; i < 32; ++i)
    z |= (std::uint64_t((a >> i) & 1u) << (2 * i)) | (std::uint64_t((b >> i) & 1u) << (2 * i + 1));
  return z;
}
}  // namespace

MultiPolygon union_of(const std::vector<const Polygon*>& all_parts) {
  std::vector<const Polygon*> parts;  // an empty part adds nothing and has no centre
  for (const Polygon* p : all_parts)
    if (!bg::is_empty(*p)) parts.push_back(p);
  if (parts.empty()) return {};
  Box all;
  bg::assign_inverse(all);
  std::vector<Point> centres;
  for (const Polygon* p : parts) {
    Box b;
    bg::envelope(*p, b);
    bg::expand(all, b);
    centres.emplace_back(0.5 * (b.min_corner().x() + b.max_corner().x()),
                         0.5 * (b.min_corner().y() + b.max_corner().y()));
  }
  const double span = std::max({all.max_corner().x() - all.min_corner().x(),
                                all.max_corner().y() - all.min_corner().y(), 1e-9});
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const double u = std::clamp((centres[k].x() - all.min_corner().x()) / span, 0.0, 1.0),
                 v = std::clamp((centres[k].y() - all.min_corner().y()) / span, 0.0, 1.0);
    order.emplace_back(z_order(static_cast<std::uint32_t>(u * 4294967295.0),
                               static_cast<std::uint32_t>(v * 4294967295.0)),
                       k);
  }
  std::sort(order.begin(), order.end());
  std::vector<MultiPolygon> level;
  for (const auto& [z, k] : order) level.push_back(MultiPolygon{*parts[k]});
  while (level.size() > 1) {
    std::vector<MultiPolygon> next;
    for (std::size_t k = 0; k + 1 < level.size(); k += 2) {
      MultiPolygon u;
      bg::union_(level[k], level[k + 1], u);
      next.push_back(std::move(u));
    }
    if (level.size() % 2) next.push_back(std::move(level.back()));
    level.swap(next);
  }
  // A union of one part is that part, in Boost.Geometry's orientation and closure.
  if (parts.size() == 1) bg::correct(level[0]);
  return level[0];
}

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

Polygon square(double cx, double cy, double r) { return rectangle(cx - r, cy - r, cx + r, cy + r); }

Polygon rectangle(double x0, double y0, double x1, double y1) {
  Polygon p;  // clockwise
  for (const Point& q : {Point(x0, y0), Point(x0, y1), Point(x1, y1), Point(x1, y0), Point(x0, y0)})
    bg::append(p.outer(), q);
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

bool is_convex(const Polygon& poly) {
  if (!poly.inners().empty()) return false;
  Polygon hull;
  bg::convex_hull(poly, hull);
  const double a = std::abs(bg::area(poly));
  return std::abs(bg::area(hull)) - a <= 1e-9 * std::max(1.0, a);
}

double overlap_depth(const Polygon& poly) {
  if (is_convex(poly)) return convex_min_width(poly);
  const double perimeter = bg::perimeter(poly);
  return perimeter > 0 ? 2.0 * std::abs(bg::area(poly)) / perimeter : 0.0;
}

namespace {
// Distance from `p` to the nearest edge of any ring of `poly`.
double distance_to_rings(const Polygon& poly, const Point& p) {
  double best = std::numeric_limits<double>::infinity();
  auto ring_distance = [&](const auto& ring) {
    for (std::size_t k = 0; k + 1 < ring.size(); ++k)
      best = std::min(best, bg::distance(p, Segment(ring[k], ring[k + 1])));
  };
  ring_distance(poly.outer());
  for (const auto& inner : poly.inners()) ring_distance(inner);
  return best;
}
}  // namespace

Point interior_point(const Polygon& poly) {
  Box box;
  bg::envelope(poly, box);
  constexpr int kGrid = 24;
  Point best;
  double best_d = -1;
  double cx = 0.5 * (box.min_corner().x() + box.max_corner().x()),
         cy = 0.5 * (box.min_corner().y() + box.max_corner().y());
  double hx = 0.5 * (box.max_corner().x() - box.min_corner().x()),
         hy = 0.5 * (box.max_corner().y() - box.min_corner().y());
  // Three rounds, each a grid over a smaller window about the best point so far.
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; j <= kGrid; ++j) {
        const Point q(cx - hx + 2 * hx * i / kGrid, cy - hy + 2 * hy * j / kGrid);
        if (!bg::within(q, poly)) continue;
        const double d = distance_to_rings(poly, q);
        if (d > best_d) best_d = d, best = q;
      }
    if (best_d < 0) break;
    cx = best.x();
    cy = best.y();
    hx *= 4.0 / kGrid;
    hy *= 4.0 / kGrid;
  }
  if (best_d < 0) bg::point_on_surface(poly, best);  // thinner than the grid
  return best;
}

}  // namespace snav::map
