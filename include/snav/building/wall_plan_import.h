// A wall plan (BIM walls and doors, or wall faces) turned into a scene: the rooms are the
// regions the walls enclose with the doors closed, and each door a doorway between the
// rooms on its two sides.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "snav/building/bim_walls.h"
#include "snav/building/import_result.h"
#include "snav/building/wall_pairing.h"

namespace snav::building {

struct WallPlanSettings {
  double min_room_area = 1.0;        // m^2; smaller regions are dropped (TooSmall)
  double sliver_thickness = 0.25;    // m; regions thinner (2 area / perimeter) are slivers
  double door_probe = 0.5;           // m searched past a door's faces for the rooms it joins
  double open_mouth_ratio = 0.15;    // a bay of the outside whose mouth is at most this share
                                     // of its outline is a room open to the outside
  double close_gap = 0.01;           // m; wall and door boxes are this much longer at each end,
                                     // so that ends that nearly meet (a door a few mm short of
                                     // its wall, a corner) close the room; kept below
                                     // simplify_tolerance, which smooths the steps it leaves
  double simplify_tolerance = 0.02;  // m; corners this close to a straight line are removed
                                     // (the steps where a door box or a wall is off by mm)
  bool keep_unreached = false;       // keep rooms no door reaches (numbered afresh)
  bool keep_open = false;            // keep rooms open to the outside as rooms
  PairingSettings pairing;

  /// Throws std::invalid_argument naming the setting and its allowed range.
  void validate() const;
};

/// The scene of a wall plan. `kind` and `source` are copied into the result. Rooms are
/// contour rooms (outer ring and holes, center_given = false) in order of their ids; a room
/// keeps the id its doors' r1/r2 give it where those agree with the geometry, else gets a
/// fresh one (and a note). Doorway ids are the doors' TAGs. When the plan has no doors at all
/// (an iS-Graphs CSV) every room is kept. Throws sgraph::SceneError when the plan has no
/// walls or encloses nothing, std::invalid_argument for bad settings.
ImportResult import_wall_plan(const std::vector<Element>& elements,
                              const WallPlanSettings& settings = {},
                              SourceKind kind = SourceKind::BimJson,
                              const std::string& source = {});

/// An SVG of the import over its source: wall boxes grey, door boxes brown, then the rooms
/// (labelled at `label_at`, by id, where given), doorways and what was left out.
std::string wall_plan_svg(const ImportResult& result, const std::vector<Element>& source,
                          const std::map<sgraph::Id, map::Point>& label_at = {});

}  // namespace snav::building
