// Boost.Geometry types used by the map: 2D points in metres, clockwise closed polygons.
#pragma once

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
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

/// Every edge of every ring (outer and holes) of `mp`.
std::vector<Segment> boundary_segments(const MultiPolygon& mp);

/// The point of segment a-b closest to p (a when the segment is a point).
Point closest_on_segment(const Point& p, const Point& a, const Point& b);

/// An axis-aligned square polygon of half-size `r` about (cx, cy).
Polygon square(double cx, double cy, double r);

/// Minimum width of a convex polygon: the smallest distance between two parallel lines that
/// hold it (taken over its edge directions). Used for how deep two rooms overlap.
double convex_min_width(const Polygon& poly);

}  // namespace snav::map
