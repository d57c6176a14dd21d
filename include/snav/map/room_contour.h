// A room's closed 2D contour from its wall half-planes (paper §3.4, "Global Map").
#pragma once

#include "snav/map/geometry.h"
#include "snav/sgraph/scene.h"

namespace snav::map {

/// The free space of one room: a convex polygon for a room of planes, any simple polygon
/// (with holes) for a room given by its contour.
struct RoomContour {
  sgraph::Id id = 0;
  std::string name;
  Point center;
  Polygon polygon;
  Box box;
  double area = 0;
  bool corridor = false;
  bool convex = true;  // convex and without holes: the straight line between two points is inside
};

/// The inside half-plane of a wall plane: the side that holds `center` (S-Graphs flips
/// normals so that d <= 0, so the normal's sign means nothing). Throws SceneError when the
/// centre lies on the plane.
HalfPlane inside_half_plane(const sgraph::Room& room, const sgraph::Plane& plane);

/// Builds the contour. A room given by its outline is that polygon, refused (SceneError)
/// when it crosses itself, a hole leaves it or meets another, or the area is near zero. A
/// finite room is cut by its four half-planes; a corridor by its two
/// planes and two caps across the free axis at centre -/+ room_length/2. Throws SceneError
/// when the planes of a pair do not enclose the centre, or the area is (near) zero.
RoomContour build_room_contour(const sgraph::Room& room);

}  // namespace snav::map
