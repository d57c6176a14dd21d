// A doorway's passage: the opening of the doorway's width bridging the wall gap between
// the two closest walls of its two rooms, centred on door_pos_w (paper §3.4).
#pragma once

#include "snav/map/geometry.h"
#include "snav/map/room_contour.h"
#include "snav/sgraph/scene.h"

namespace snav::map {

struct DoorwayPassage {
  sgraph::Id id = 0;
  sgraph::Id room1_id = 0, room2_id = 0;
  Point center;  // door_pos_w
  double width = 0;
  bool open = true;
  Point mouth1, mouth2;  // centre of the opening on room1's / room2's wall
  // The two jambs on each side: where the opening meets room1's and room2's walls.
  Point jamb1a, jamb1b, jamb2a, jamb2b;
  Polygon polygon;   // the passage, overlapping each room by `overlap`
  double depth = 0;  // wall thickness crossed, metres
};

struct PassageSettings {
  double snap_distance = 0.5;   // door_pos_w at most this far from each room's wall
  double overlap = 0.02;        // passage reaches this far into each room, so the union is joined
  double end_tolerance = 0.05;  // opening may run past a wall's end by this much
};

/// Builds the passage. Throws SceneError when the doorway lies nowhere near the walls of
/// its two rooms, when the walls found do not face each other, or when the opening is
/// wider than the wall it is cut into.
DoorwayPassage build_doorway_passage(const sgraph::Doorway& door, const RoomContour& room1,
                                     const RoomContour& room2, const PassageSettings& settings);

}  // namespace snav::map
