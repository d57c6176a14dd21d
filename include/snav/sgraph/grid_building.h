// A generator of grid buildings: rooms in rows and columns behind walls of one thickness,
// a random spanning tree of doorways (so every room is reachable) plus a share of the other
// walls with a doorway (cycles), each doorway at a random offset along its wall. Walls line
// up across the whole building, the regular case that real floors and stress tests bring.
#pragma once

#include <cstdint>

#include "snav/sgraph/scene.h"

namespace snav::sgraph {

struct GridBuildingSpec {
  int rows = 4, cols = 4;
  double room_width = 4.0;      // clear size along x, metres
  double room_depth = 4.0;      // clear size along y, metres
  double wall = 0.15;           // wall thickness, metres
  double door_width = 0.9;      // clear width of every doorway, metres
  double extra_doorways = 0.3;  // share of the walls beyond the spanning tree given a doorway
  bool centred_doors = false;   // doorways at the middle of each wall, not at random offsets
  std::uint32_t seed = 1;

  /// Throws std::invalid_argument naming the setting and its allowed range.
  void validate() const;
};

/// The building as a scene: room (r, c) has id 1 + r * cols + c and name "r<r>c<c>", its
/// lower-left corner at (c * (room_width + wall), r * (room_depth + wall)); doorway ids start
/// at 100000. Reproducible from the spec.
Scene make_grid_building(const GridBuildingSpec& spec);

}  // namespace snav::sgraph
