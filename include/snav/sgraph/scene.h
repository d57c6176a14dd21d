// The S-Graphs data model: rooms bounded by wall planes, and doorways joining them.
// Plain values mirroring situational_graphs_msgs/RoomsData (see docs/scene-format.md).
// Units: metres, frame `map`, z up.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snav::sgraph {

using Id = std::int64_t;

/// Where an element came from, for error messages: file and 1-based line (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
};

/// A wall plane nx*x + ny*y + nz*z + d = 0 (PlaneData). The normal's sign carries no meaning:
/// the inside is the side that holds the room's centre.
struct Plane {
  Id id = 0;
  double nx = 0, ny = 0, nz = 0, d = 0;
  SourceLocation where;
};

struct Vec2 {
  double x = 0, y = 0;
};

/// A room (RoomData): two x-planes and two y-planes for a finite room; two planes of one
/// kind and a `length` along the free axis for a corridor. Or, beyond RoomData, a room given
/// by its outline: a `contour` (a simple polygon of any shape) and the `holes` in it.
struct Room {
  Id id = 0;
  std::string name;  // optional label (not in S-Graphs); queries may use it
  std::vector<Id> neighbour_ids;
  Vec2 length;  // room_length (x, y)
  Vec2 center;  // room_center.position (x, y)
  std::vector<Plane> x_planes;
  std::vector<Plane> y_planes;
  /// The outline's corners in order (either way round), and the outlines of columns or fixed
  /// furniture inside it. Empty for a room of planes.
  std::vector<Vec2> contour;
  std::vector<std::vector<Vec2>> holes;
  /// False for a contour room written without room_center: the map then picks a point well
  /// inside the outline (the centroid of an L-shaped room can lie outside it).
  bool center_given = true;
  SourceLocation where;

  bool has_contour() const { return !contour.empty(); }
  bool is_corridor() const { return !has_contour() && x_planes.empty() != y_planes.empty(); }
  /// Name if present, else "room <id>", for messages and drawings.
  std::string label() const;
};

enum class DoorState { Open, Closed };

/// A doorway (S-Graphs' DoorWays struct plus a width): the opening between two rooms.
struct Doorway {
  Id id = 0;
  Id room1_id = 0;
  Id room2_id = 0;
  Vec2 pos;            // door_pos_w, centre of the opening
  double width = 0.0;  // clear width of the opening, metres
  DoorState state = DoorState::Open;
  SourceLocation where;
};

/// Plausible ranges of the scene's settings, metres: outside them a value is a unit or typing
/// mistake, refused at load with its line. Walls: the open interval the simulator accepts.
inline constexpr double kMinWallHeight = 0.1, kMaxWallHeight = 100.0;
/// Doorway widths (and the default width), a closed interval.
inline constexpr double kMinDoorWidth = 0.05, kMaxDoorWidth = 50.0;

/// A whole scene as loaded. Field checks are done by the loaders; geometric checks
/// (closure, overlap, doorway placement) when the map is built.
struct Scene {
  std::string source;  // file the rooms came from
  std::string frame_id = "map";
  double default_door_width = 0.9;
  double wall_height = 2.5;
  std::vector<Room> rooms;
  std::vector<Doorway> doorways;

  /// Room by id, or nullptr.
  const Room* find_room(Id id) const;
  /// Room by exact name, or nullptr.
  const Room* find_room_by_name(const std::string& name) const;
  /// Doorway by id, or nullptr.
  const Doorway* find_doorway(Id id) const;
};

}  // namespace snav::sgraph
