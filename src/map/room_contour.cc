#include "snav/map/room_contour.h"

#include <cmath>

#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/yaml_document.h"

namespace snav::map {
namespace {

using sgraph::SceneError;

std::string tag(const sgraph::Room& r) { return "room " + std::to_string(r.id); }

constexpr double kMinRoomArea = 0.01;  // m^2; below it a room is a mistake, not a cupboard

// Unit inward normals of a pair must point towards each other, else the centre is not
// between the two walls.
void check_pair(const sgraph::Room& room, const std::vector<sgraph::Plane>& pair,
                const HalfPlane& a, const HalfPlane& b, const char* axis) {
  const double dot =
      (a.nx * b.nx + a.ny * b.ny) / (std::hypot(a.nx, a.ny) * std::hypot(b.nx, b.ny));
  if (dot > -0.5)
    throw SceneError(room.where, tag(room),
                     "centre (" + std::to_string(room.center.x) + ", " +
                         std::to_string(room.center.y) + ") is not inside its own " + axis +
                         "-planes " + std::to_string(pair[0].id) + " and " +
                         std::to_string(pair[1].id) + " (both walls lie on one side of it)",
                     "put room_center between the room's opposite walls");
}

Polygon::ring_type to_ring(const std::vector<sgraph::Vec2>& corners) {
  Polygon::ring_type ring;
  for (const sgraph::Vec2& v : corners) {
    const Point p(v.x, v.y);
    if (ring.empty() || !bg::equals(ring.back(), p)) ring.push_back(p);  // repeats mean nothing
  }
  if (ring.size() > 1 && bg::equals(ring.front(), ring.back())) ring.pop_back();  // closed by hand
  if (!ring.empty()) ring.push_back(ring.front());
  return ring;
}

RoomContour outline_contour(const sgraph::Room& room) {
  Polygon poly;
  poly.outer() = to_ring(room.contour);
  for (const auto& h : room.holes) poly.inners().push_back(to_ring(h));
  bg::correct(poly);
  // The common mistakes in words of their own; Boost.Geometry's reason for the rest.
  std::string why;
  if (poly.outer().size() < 4) {
    why = "fewer than 3 distinct corners";
  } else if (bg::intersects(poly.outer())) {
    why = "its edges cross each other";
  } else {
    for (std::size_t h = 0; h < poly.inners().size() && why.empty(); ++h) {
      Polygon hole;
      hole.outer().assign(poly.inners()[h].begin(), poly.inners()[h].end());
      bg::correct(hole);
      Polygon outline;
      outline.outer() = poly.outer();
      if (hole.outer().size() < 4 || bg::intersects(hole.outer()))
        why = "hole " + std::to_string(h + 1) + " crosses itself";
      else if (!bg::within(hole, outline))
        why = "hole " + std::to_string(h + 1) + " is not inside the outline";
    }
  }
  if (std::string reason; why.empty() && !bg::is_valid(poly, reason)) why = reason;
  if (!why.empty())
    throw SceneError(room.where, tag(room), "its contour is not a simple polygon (" + why + ")",
                     "list the corners in order around the room, no edge crossing another; "
                     "holes inside the outline and apart from each other");
  RoomContour c;
  c.id = room.id;
  c.name = room.name;
  c.polygon = poly;
  c.area = std::abs(bg::area(poly));
  if (c.area < kMinRoomArea)
    throw SceneError(room.where, tag(room),
                     "its contour encloses " + std::to_string(c.area) + " m^2 (zero or near zero)",
                     "give the room's corners in metres");
  bg::envelope(poly, c.box);
  c.convex = is_convex(poly);
  if (room.center_given) {
    c.center = Point(room.center.x, room.center.y);
    if (!bg::covered_by(c.center, poly))
      throw SceneError(room.where, tag(room), "room_center is not inside its contour",
                       "put room_center inside the room, or leave it out to have one chosen");
  } else {
    c.center = interior_point(poly);
  }
  return c;
}

}  // namespace

HalfPlane inside_half_plane(const sgraph::Room& room, const sgraph::Plane& p) {
  const double n = std::hypot(p.nx, p.ny);
  // Vertical walls only: drop nz (the z-term is zero on the floor plane z = 0).
  const double s = (p.nx * room.center.x + p.ny * room.center.y + p.d) / n;
  if (std::abs(s) < 1e-6)
    throw SceneError(p.where.line ? p.where : room.where, tag(room),
                     "centre lies on its own plane " + std::to_string(p.id),
                     "put room_center inside the room");
  const double sign = s > 0 ? 1.0 : -1.0;
  return {sign * p.nx / n, sign * p.ny / n, sign * p.d / n};
}

RoomContour build_room_contour(const sgraph::Room& room) {
  if (room.has_contour()) return outline_contour(room);
  std::vector<HalfPlane> halves;
  auto add_pair = [&](const std::vector<sgraph::Plane>& pair, const char* axis) {
    if (pair.empty()) return;
    const HalfPlane a = inside_half_plane(room, pair[0]);
    const HalfPlane b = inside_half_plane(room, pair[1]);
    check_pair(room, pair, a, b, axis);
    halves.push_back(a);
    halves.push_back(b);
  };
  add_pair(room.x_planes, "x");
  add_pair(room.y_planes, "y");

  if (room.is_corridor()) {
    // Walls run along t, the direction perpendicular to the mean inward normal.
    const HalfPlane& a = halves[0];
    const HalfPlane& b = halves[1];
    double mx = a.nx - b.nx, my = a.ny - b.ny;
    const double m = std::hypot(mx, my);
    mx /= m;
    my /= m;
    const double tx = -my, ty = mx;
    const double half = 0.5 * (room.x_planes.empty() ? room.length.x : room.length.y);
    const double tc = tx * room.center.x + ty * room.center.y;
    halves.push_back({tx, ty, -tc + half});   // t.p <= tc + half
    halves.push_back({-tx, -ty, tc + half});  // t.p >= tc - half
  }

  // Start from a square that surely holds the room: twice the farthest wall from the centre.
  double reach = 1.0;
  for (const HalfPlane& h : halves)
    reach = std::max(reach, 2.0 * std::abs(h.eval(Point(room.center.x, room.center.y))));
  Polygon poly = square(room.center.x, room.center.y, reach);
  for (const HalfPlane& h : halves) poly = clip_to_half_plane(poly, h);

  RoomContour c;
  c.id = room.id;
  c.name = room.name;
  c.center = Point(room.center.x, room.center.y);
  c.corridor = room.is_corridor();
  c.polygon = poly;
  c.area = poly.outer().empty() ? 0.0 : std::abs(bg::area(poly));
  if (c.area < kMinRoomArea)
    throw SceneError(
        room.where, tag(room),
        "its planes enclose an area of " + std::to_string(c.area) + " m^2 (zero or near zero)",
        "check the planes' d values: opposite walls must be apart");
  bg::envelope(poly, c.box);
  const double extent = std::max(c.box.max_corner().x() - c.box.min_corner().x(),
                                 c.box.max_corner().y() - c.box.min_corner().y());
  if (extent >= 1.99 * reach)
    throw SceneError(room.where, tag(room), "its planes do not close it (the contour is unbounded)",
                     "give two x-planes and two y-planes that face each other");
  if (!bg::covered_by(c.center, poly))
    throw SceneError(room.where, tag(room), "centre is not inside its own planes",
                     "put room_center inside the room");
  return c;
}

}  // namespace snav::map
