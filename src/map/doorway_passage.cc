#include "snav/map/doorway_passage.h"

#include <cmath>
#include <limits>

#include "snav/sgraph/scene_error.h"

namespace snav::map {
namespace {

using sgraph::SceneError;

struct WallHit {
  Point a, b;  // the wall edge
  Point foot;  // door_pos projected on the edge's line
  double distance = std::numeric_limits<double>::infinity();
  double along = 0;  // position of the foot along a->b, metres
  double length = 0;
};

WallHit nearest_wall(const Polygon& poly, const Point& q) {
  WallHit best;
  const auto& ring = poly.outer();
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    const Point& a = ring[i];
    const Point& b = ring[i + 1];
    const double d = bg::distance(q, Segment(a, b));
    if (d < best.distance) {
      const double len = bg::distance(a, b);
      const double ux = (b.x() - a.x()) / len, uy = (b.y() - a.y()) / len;
      const double s = (q.x() - a.x()) * ux + (q.y() - a.y()) * uy;
      best = {a, b, Point(a.x() + s * ux, a.y() + s * uy), d, s, len};
    }
  }
  return best;
}

}  // namespace

DoorwayPassage build_doorway_passage(const sgraph::Doorway& door, const RoomContour& r1,
                                     const RoomContour& r2, const PassageSettings& st) {
  const std::string tag = "doorway " + std::to_string(door.id);
  const Point q(door.pos.x, door.pos.y);
  const WallHit w1 = nearest_wall(r1.polygon, q);
  const WallHit w2 = nearest_wall(r2.polygon, q);
  auto check_near = [&](const WallHit& w, const RoomContour& r) {
    if (w.distance > st.snap_distance)
      throw SceneError(door.where, tag,
                       "lies " + std::to_string(w.distance) + " m from the nearest wall of room " +
                           std::to_string(r.id) + " (nowhere near it; limit " +
                           std::to_string(st.snap_distance) + " m)",
                       "put door_pos_w in the wall between rooms " + std::to_string(door.room1_id) +
                           " and " + std::to_string(door.room2_id));
  };
  check_near(w1, r1);
  check_near(w2, r2);

  const double ux = (w1.b.x() - w1.a.x()) / w1.length, uy = (w1.b.y() - w1.a.y()) / w1.length;
  const double vx = (w2.b.x() - w2.a.x()) / w2.length, vy = (w2.b.y() - w2.a.y()) / w2.length;
  if (std::abs(ux * vx + uy * vy) < std::cos(20.0 * M_PI / 180.0))
    throw SceneError(door.where, tag,
                     "the nearest walls of rooms " + std::to_string(r1.id) + " and " +
                         std::to_string(r2.id) + " do not face each other",
                     "put door_pos_w in the wall the two rooms share");

  const double half = 0.5 * door.width;
  auto check_fits = [&](const WallHit& w, const RoomContour& r) {
    if (w.along - half < -st.end_tolerance || w.along + half > w.length + st.end_tolerance)
      throw SceneError(door.where, tag,
                       "its opening (" + std::to_string(door.width) +
                           " m) runs past the end of room " + std::to_string(r.id) + "'s wall",
                       "reduce the width or move door_pos_w along the wall");
  };
  check_fits(w1, r1);
  check_fits(w2, r2);

  DoorwayPassage p;
  p.id = door.id;
  p.room1_id = door.room1_id;
  p.room2_id = door.room2_id;
  p.center = q;
  p.width = door.width;
  p.open = door.state == sgraph::DoorState::Open;
  p.mouth1 = w1.foot;
  p.mouth2 = w2.foot;
  p.depth = bg::distance(w1.foot, w2.foot);

  // Across the wall, from room1 into room2; falls back to room1's inward normal when the
  // rooms touch (zero-thickness wall).
  double cx = w2.foot.x() - w1.foot.x(), cy = w2.foot.y() - w1.foot.y();
  double cl = std::hypot(cx, cy);
  if (cl < 1e-9) {
    cx = r2.center.x() - r1.center.x();
    cy = r2.center.y() - r1.center.y();
    cl = std::hypot(cx, cy);
  }
  cx /= cl;
  cy /= cl;
  const double o = st.overlap;
  // Opening axis along room1's wall; the same half-width on both faces.
  p.jamb1a = Point(w1.foot.x() - ux * half, w1.foot.y() - uy * half);
  p.jamb1b = Point(w1.foot.x() + ux * half, w1.foot.y() + uy * half);
  p.jamb2a = Point(w2.foot.x() - ux * half, w2.foot.y() - uy * half);
  p.jamb2b = Point(w2.foot.x() + ux * half, w2.foot.y() + uy * half);
  bg::append(p.polygon.outer(), Point(p.jamb1a.x() - cx * o, p.jamb1a.y() - cy * o));
  bg::append(p.polygon.outer(), Point(p.jamb1b.x() - cx * o, p.jamb1b.y() - cy * o));
  bg::append(p.polygon.outer(), Point(p.jamb2b.x() + cx * o, p.jamb2b.y() + cy * o));
  bg::append(p.polygon.outer(), Point(p.jamb2a.x() + cx * o, p.jamb2a.y() + cy * o));
  bg::append(p.polygon.outer(), Point(p.jamb1a.x() - cx * o, p.jamb1a.y() - cy * o));
  bg::correct(p.polygon);
  return p;
}

}  // namespace snav::map
