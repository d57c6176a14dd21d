#include "sgraph/scene_checks.h"

#include <cmath>
#include <unordered_map>

#include "sgraph/scene_error.h"

namespace snav::sgraph {
namespace {

std::string room_tag(const Room& r) { return "room " + std::to_string(r.id); }
std::string door_tag(const Doorway& d) { return "doorway " + std::to_string(d.id); }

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
  if (!(scene.default_door_width > 0))
    throw SceneError({scene.source, 0}, "", "default_door_width must be positive",
                     "give a width in metres");
  if (!(scene.wall_height > 0))
    throw SceneError({scene.source, 0}, "", "wall_height must be positive",
                     "give a height in metres");

  std::unordered_map<Id, const Room*> rooms;
  for (const Room& r : scene.rooms) {
    auto [it, fresh] = rooms.emplace(r.id, &r);
    if (!fresh)
      throw SceneError(
          r.where, room_tag(r),
          "duplicate room id (also at line " + std::to_string(it->second->where.line) + ")",
          "give every room its own id");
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
