// A scene written for other stacks: as S-Graphs' own messages (sgraphs_echo_export.h) or as
// a map_server occupancy map, with the rooms as a label image (the truth a segmentation of
// that map is scored against). What `snav export` runs.
#pragma once

#include <string>

#include "snav/building/occupancy_map.h"
#include "snav/map/global_map.h"

namespace snav::building {

struct OccupancyExport {
  double resolution = 0.05;  // metres per cell
  double padding = 0.5;      // metres of occupied cells around the free space
  void validate() const;     // throws std::invalid_argument
};

/// The map rasterised (rasterize_map: open doorways free, closed ones and walls occupied).
OccupancyMap occupancy_of(const map::GlobalMap& map, const OccupancyExport& settings);

/// The rooms on the cells of `grid` as an RGB PNG: black no room, room k of the scene (in its
/// order, from 1; at most 65535) the colour (0, k / 256, k % 256), never a grey;
/// load_label_image reads it back.
std::string label_png(const map::GlobalMap& map, const OccupancyMap& grid);

}  // namespace snav::building
