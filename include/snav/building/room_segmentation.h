// Room segmentation of an occupancy map by the distance transform (Bormann et al., ICRA
// 2016, "Room segmentation: survey, implementation, and analysis"): the free space's
// distance to the nearest obstacle is thresholded at increasing levels, and where a part of
// the free space splits into room-sized parts, each of them seeds a room; the seeds grow
// back over the free space as wavefronts until they meet. Where two rooms meet through an
// opening of a door's width there is a doorway; along a wider one, or around an obstacle
// only they surround (a column), they are one room.
// Bormann et al. pick one level for the whole map (the one giving the most room-sized
// parts); here each part climbs the levels on its own, so that a narrow corridor keeps its
// seed while a wide room beside it is still being split off (room_segmentation.cc).
// Chosen over the morphological method (the same idea, but erosion is anisotropic on a
// grid) and over Voronoi segmentation (needs a pruned skeleton, fragile on noisy walls): of
// the methods Bormann et al. compare it is the simplest that scores near the best.
#pragma once

#include <cstddef>
#include <vector>

#include "snav/building/import_result.h"
#include "snav/building/occupancy_map.h"

namespace snav::building {

struct SegmentationSettings {
  double min_room_area = 1.0;      // m^2: a smaller free region is no room (dropped)
  double max_room_area = 250.0;    // m^2: a larger room is kept, with a note (the outside?)
  double min_door_width = 0.5;     // m: a narrower opening is no doorway (the rooms stay apart)
  double max_door_width = 2.0;     // m: rooms meeting along a wider opening are one room
  double min_narrowing = 0.3;      // m: a doorway is this much narrower than both its rooms'
                                   // widest inscribed discs, else the rooms are one
  double min_obstacle_area = 0.02;  // m^2: smaller obstacles in the free space are noise, cleared
  double level_step = 0;           // m between distance levels; 0: half a cell
  bool keep_unreached = false;     // keep rooms no doorway joins to the largest group of rooms

  /// Throws std::invalid_argument naming the setting and its allowed range.
  void validate() const;
};

/// An opening where two rooms meet, in grid coordinates (cells, from the lower-left corner).
struct SegmentedDoorway {
  int room1 = 0, room2 = 0;   // labels, room1 < room2
  double gx = 0, gy = 0;      // centre: the middle of the cells where the two rooms touch
  double ux = 1, uy = 0;      // unit direction along the opening, in the grid
  double width = 0;           // m: twice the distance to the nearest obstacle at the widest
                              // point of the contact (the opening's clear width)
};

/// Free cells that became no room, and why.
struct DroppedCells {
  DroppedRegion::Why why = DroppedRegion::Why::TooSmall;
  std::vector<std::size_t> cells;  // indices into the map's cells
};

struct Segmentation {
  LabelGrid labels;  // 0: no room; rooms 1..rooms, numbered in reading order (top-left first)
  int rooms = 0;
  std::vector<SegmentedDoorway> doorways;  // sorted by (room1, room2, position)
  std::vector<DroppedCells> dropped;
  double level = 0;  // m: the highest distance level at which a part split into rooms
  int seeds = 0;     // rooms seeded, before merging across wide openings
  int merged = 0;    // pairs of seeds joined: met along a wide opening, around an obstacle
                     // only they surround, or across a cut no narrower than the rooms
  int large_rooms = 0;  // rooms above max_room_area, kept
  int specks = 0;       // free parts smaller than min_obstacle_area, left out unlisted
  double speck_area = 0;  // m^2, all of them
};

/// Segments the free cells (value 0) of `map`; every other cell (occupied, unknown, scaled)
/// is an obstacle.
/// Throws std::invalid_argument for invalid settings.
Segmentation segment_rooms(const OccupancyMap& map, const SegmentationSettings& settings);

}  // namespace snav::building
