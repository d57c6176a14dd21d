// Bare wall faces (planes, as the iS-Graphs CSV and the JSON companion give them) turned
// into wall boxes: the two faces of one wall are paired, a face left alone gets a wall of a
// default thickness behind it.
#pragma once

#include <vector>

#include "snav/building/bim_walls.h"

namespace snav::building {

struct PairingSettings {
  double max_angle_deg = 5.0;      // the two faces' normals are opposite within this
  double min_gap = 0.02;           // metres between the faces of one wall, at least
  double max_gap = 0.6;            // and at most
  double min_overlap = 0.05;       // metres the faces overlap along the wall, at least
  double default_thickness = 0.1;  // metres, behind a face with no partner

  /// Throws std::invalid_argument naming the setting and its allowed range.
  void validate() const;
};

struct PairedWalls {
  std::vector<Element> walls;  // every wall as a box: those given as boxes, and the faces'
  int paired = 0;              // faces that found the other face of their wall
  int unpaired = 0;            // faces given the default thickness
};

/// Pairs the faces among `elements` (walls of zero thickness): a face's partner is the
/// nearest face behind it (on its -normal side, min_gap..max_gap away) whose normal is
/// opposite and which overlaps it along the wall. Two faces that are each other's partner
/// make one wall spanning both; a face whose partner pairs elsewhere (one face of a long wall
/// against two shorter ones on the other side) gets its own box reaching the partner. Walls
/// with a thickness pass through unchanged; doors are left out.
PairedWalls pair_faces(const std::vector<Element>& elements, const PairingSettings& settings = {});

}  // namespace snav::building
