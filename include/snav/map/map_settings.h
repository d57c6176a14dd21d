// Settings of the global map reconstruction, in one struct, validated loudly.
#pragma once

#include "snav/map/doorway_passage.h"

namespace snav::map {

struct MapSettings {
  double sdf_resolution = 0.05;     // metres per SDF cell
  double sdf_margin = 0.5;          // metres of grid around the free space's bounding box
  double overlap_tolerance = 0.05;  // rooms may overlap this deep (min width; S-Graphs noise)
  PassageSettings passage;

  /// Throws std::invalid_argument naming the setting and its allowed range.
  void validate() const;
};

}  // namespace snav::map
