// Start and goal of a query: a point "x,y", a room id, or a room name ("go to the kitchen").
#pragma once

#include <string>

#include "snav/map/global_map.h"
#include "snav/sgraph/scene.h"

namespace snav::semantic {

struct Endpoint {
  sgraph::Id room = 0;
  map::Point point;  // the given point, or the room's centre
  std::string text;  // as the user wrote it
};

/// Resolves `text` against the map: "x,y" must lie inside a room (a point in a doorway or
/// a wall is refused); otherwise a room id, then a room name. Throws std::invalid_argument
/// with what was tried.
Endpoint resolve_endpoint(const std::string& text, const map::GlobalMap& map);
/// "x,y" in millimetres' precision: the text resolve_endpoint reads back as `p`.
std::string format_point(const map::Point& p);

}  // namespace snav::semantic
