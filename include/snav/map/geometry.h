// Boost.Geometry types used by the map: 2D points in metres, clockwise closed polygons.
#pragma once

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/geometry/algorithms/point_on_surface.hpp>
#include <vector>

namespace snav::map {

namespace bg = boost::geometry;

using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point>;  // clockwise, closed
using MultiPolygon = bg::model::multi_polygon<Polygon>;
using Box = bg::model::box<Point>;
using Segment = bg::model::segment<Point>;

/// A half-plane {p : n.p + c >= 0} in 2D.
struct HalfPlane {
  double nx = 0, ny = 0, c = 0;
  double eval(const Point& p) const { return nx * p.x() + ny * p.y() + c; }
};

/// Clips `poly` to a half-plane (Boost.Geometry intersection with a large quad that stands
/// for the half-plane). Returns the empty polygon when nothing is left.
Polygon clip_to_half_plane(const Polygon& poly, const HalfPlane& h);

/// The union of `parts`, merged pairwise in a balanced tree over their order along a
/// Z-order curve, so that each merge joins neighbours: O(n log n) where adding one part at a
/// time to the growing union is O(n^2) (seconds at a thousand rooms).
MultiPolygon union_of(const std::vector<const Polygon*>& parts);

/// Every edge of every ring (outer and holes) of `mp`.
std::vector<Segment> boundary_segments(const MultiPolygon& mp);

/// The point of segment a-b closest to p (a when the segment is a point).
Point closest_on_segment(const Point& p, const Point& a, const Point& b);

/// An axis-aligned square polygon of half-size `r` about (cx, cy).
Polygon square(double cx, double cy, double r);
/// The axis-aligned rectangle [x0, x1] x [y0, y1] as a polygon.
Polygon rectangle(double x0, double y0, double x1, double y1);

/// Minimum width of a convex polygon: the smallest distance between two parallel lines that
/// hold it (taken over its edge directions). Used for how deep two rooms overlap.
double convex_min_width(const Polygon& poly);

/// How deep a polygon of any shape is: convex_min_width for a convex one, else twice its
/// area over its perimeter (a strip's width), since a thin L has a wide hull.
double overlap_depth(const Polygon& poly);

/// Whether the polygon is convex and has no holes (a straight line between two of its
/// points stays in it).
bool is_convex(const Polygon& poly);

/// A point well inside `poly` (near the farthest from its boundary, found on a grid and
/// refined): a label position and an inside point for an L-shaped or holed outline, whose
/// centroid can lie outside.
Point interior_point(const Polygon& poly);

}  // namespace snav::map
