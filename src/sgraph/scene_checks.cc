#include "sgraph/scene_checks.h"

#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "snav/sgraph/scene_error.h"

namespace snav::sgraph {
namespace {

std::string room_tag(const Room& r) { return "room " + std::to_string(r.id); }
std::string door_tag(const Doorway& d) { return "doorway " + std::to_string(d.id); }

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void check_plane(const Room& room, const Plane& p) {
  const double n = std::sqrt(p.nx * p.nx + p.ny * p.ny + p.nz * p.nz);
  if (n < 1e-9)
    throw SceneError(p.where, room_tag(room),
                     "plane " + std::to_string(p.id) + " has a zero normal",
                     "give the plane's normal (nx, ny, nz)");
  if (std::hypot(p.nx, p.ny) < 0.5 * n)
    throw SceneError(
        p.where, room_tag(room),
        "plane " + std::to_string(p.id) + " is not a wall (its normal is mostly vertical)",
        "list only vertical wall planes");
}

void check_room(const Room& r) {
  if (r.has_contour()) {
    // The outline's shape (simple, holes inside) is checked when the map is built.
    if (!r.x_planes.empty() || !r.y_planes.empty())
      throw SceneError(r.where, room_tag(r), "has both a contour and wall planes",
                       "give a room either `contour:` or `x_planes:`/`y_planes:`, not both");
    if (r.contour.size() < 3)
      throw SceneError(r.where, room_tag(r), "its contour has fewer than 3 corners",
                         "list at least three corners, in order around the room");
    for (const auto& hole : r.holes)
      if (hole.size() < 3)
        throw SceneError(r.where, room_tag(r), "a hole has fewer than 3 corners",
                         "list at least three corners, in order around the hole");
    return;
  }
  const std::size_t nx = r.x_planes.size(), ny = r.y_planes.size();
  const bool finite = nx == 2 && ny == 2;
  const bool corridor = (nx == 2 && ny == 0) || (nx == 0 && ny == 2);
  if (!finite && !corridor)
    throw SceneError(r.where, room_tag(r),
                     "has " + std::to_string(nx) + " x-planes and " + std::to_string(ny) +
                         " y-planes: not enough planes to close it",
                     "a room needs 2 x-planes and 2 y-planes, a corridor 2 planes of one kind");
  for (const Plane& p : r.x_planes) check_plane(r, p);
  for (const Plane& p : r.y_planes) check_plane(r, p);
  if (corridor) {
    const double along = nx == 2 ? r.length.y : r.length.x;
    if (!(along > 0))
      throw SceneError(r.where, room_tag(r),
                       std::string("is a corridor but room_length.") + (nx == 2 ? "y" : "x") +
                           " is not positive",
                       "give the corridor's length along its free axis in room_length");
  }
}

}  // namespace

void check_scene_fields(const Scene& scene) {
  if (scene.rooms.empty())
    throw SceneError({scene.source, 0}, "", "the scene has no rooms",
                     "list at least one room under `rooms:`");
  // The loaders refuse these with their line; scenes built in code meet the same ranges.
  if (!(scene.default_door_width >= kMinDoorWidth && scene.default_door_width <= kMaxDoorWidth))
    throw SceneError({scene.source, 0}, "",
                     "default_door_width " + shortest(scene.default_door_width) +
                         " m is out of range [" + shortest(kMinDoorWidth) + ", " +
                         shortest(kMaxDoorWidth) + "] m",
                     "give a width in metres");
  if (!(scene.wall_height > kMinWallHeight && scene.wall_height < kMaxWallHeight))
    throw SceneError({scene.source, 0}, "",
                     "wall_height " + shortest(scene.wall_height) + " m is out of range (" +
                         shortest(kMinWallHeight) + ", " + shortest(kMaxWallHeight) + ") m",
                     "give a height in metres");

  std::unordered_map<Id, const Room*> rooms;
  std::unordered_map<std::string, const Room*> names;
  for (const Room& r : scene.rooms) {
    auto [it, fresh] = rooms.emplace(r.id, &r);
    if (!fresh)
      throw SceneError(
          r.where, room_tag(r),
          "duplicate room id (also at line " + std::to_string(it->second->where.line) + ")",
          "give every room its own id");
    // A query names a room by its name: two rooms of one name would leave it to chance.
    if (!r.name.empty()) {
      auto [named, unique] = names.emplace(r.name, &r);
      if (!unique)
        throw SceneError(r.where, room_tag(r),
                         "duplicate room name '" + r.name + "' (also room " +
                             std::to_string(named->second->id) + " at line " +
                             std::to_string(named->second->where.line) + ")",
                         "give every room its own name");
    }
    check_room(r);
  }
  std::unordered_map<Id, const Doorway*> doors;
  for (const Doorway& d : scene.doorways) {
    auto [it, fresh] = doors.emplace(d.id, &d);
    if (!fresh)
      throw SceneError(
          d.where, door_tag(d),
          "duplicate doorway id (also at line " + std::to_string(it->second->where.line) + ")",
          "give every doorway its own id");
    if (!(d.width > 0))
      throw SceneError(d.where, door_tag(d),
                       "width must be positive, got " + std::to_string(d.width),
                       "give the clear width of the opening in metres");
    if (!(d.width >= kMinDoorWidth && d.width <= kMaxDoorWidth))
      throw SceneError(d.where, door_tag(d),
                       "width " + shortest(d.width) + " m is out of range [" +
                           shortest(kMinDoorWidth) + ", " + shortest(kMaxDoorWidth) + "] m",
                       "give the clear width of the opening in metres");
    for (Id rid : {d.room1_id, d.room2_id})
      if (!rooms.count(rid))
        throw SceneError(d.where, door_tag(d),
                         "names room " + std::to_string(rid) + ", which does not exist",
                         "use the id of one of the scene's rooms");
    if (d.room1_id == d.room2_id)
      throw SceneError(d.where, door_tag(d),
                       "joins room " + std::to_string(d.room1_id) + " to itself",
                       "a doorway joins two different rooms");
  }
}

}  // namespace snav::sgraph
