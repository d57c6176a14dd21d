// Doorways a plan of walls shows only as gaps: the iS-Graphs CSV has no doors, and its
// walls stop either side of each opening. A gap of a door's width between two pieces of one
// wall is taken for a door, so that the rooms either side stay two rooms joined by a doorway
// instead of one region.
#pragma once

#include <vector>

#include "snav/building/bim_walls.h"

namespace snav::building {

struct OpeningSettings {
  double min_width = 0.6;      // metres: narrower gaps are joints or noise, not doors
  double max_width = 2.0;      // metres: wider gaps are open passages, left open
  double max_offset = 0.05;    // metres between the two pieces' centre lines
  double max_angle_deg = 3.0;  // between the two pieces' directions
  double max_apart = 0.3;      // metres across between two gaps side by side that are one
                               // opening (the faces of one wall given as boxes, each of part
                               // of its thickness)
  /// Throws std::invalid_argument naming the setting and its allowed range.
  void validate() const;
};

/// A door element (r1 = r2 = 0: the file names no rooms) for every gap of a door's width
/// between two collinear wall boxes of `walls` (thick walls; pair bare faces first) that no
/// other wall fills; gaps side by side across the wall (within max_apart) are one door whose
/// box spans them all. Tags count on from the largest tag in `walls` (from the smallest free
/// positive ones where that would pass the largest 64-bit id).
std::vector<Element> doors_in_gaps(const std::vector<Element>& walls,
                                   const OpeningSettings& settings = {});

}  // namespace snav::building
