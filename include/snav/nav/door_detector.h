// Seeing a closed door with the lidar. The rule, for one doorway and one scan:
//  - the doorway is looked at only from within `range` metres of the mouth on the robot's
//    side (the nearer one);
//  - a ray counts when it passes straight through the opening: it crosses both mouths'
//    segments, each shrunk by `jamb_margin` at both jambs (rays grazing a jamb see the wall);
//  - of those, a ray that returns before the near mouth (by more than `margin`) is occluded
//    by something else and is left out; the rest are "considered";
//  - a considered ray is a hit when it returns before the far mouth plus `margin`: something
//    fills the opening;
//  - the doorway is seen closed when at least `min_rays` rays are considered and at least
//    `min_fraction` of them hit, and seen open when as many are considered and at most
//    1 - min_fraction of them hit; anything else is not seen either way.
// The navigator acts on a doorway seen closed in `confirm` scans in a row. Nothing here
// reads the simulation: only the map and the scan.
#pragma once

#include "snav/map/doorway_passage.h"
#include "snav/sim/lidar.h"

namespace snav::nav {

struct DetectorSettings {
  double range = 3.0;         // m from the sensor to the near mouth
  double jamb_margin = 0.08;  // m cut off each end of the opening
  double margin = 0.06;       // m of range noise allowed at the mouths
  int min_rays = 3;
  double min_fraction = 0.8;
  int confirm = 2;  // scans in a row

  void validate() const;  // throws std::invalid_argument
};

enum class DoorSight { Unseen, Open, Closed };

struct DoorObservation {
  DoorSight sight = DoorSight::Unseen;
  int considered = 0, hits = 0;
  double distance = 0;  // m from the sensor to the near mouth
};

/// Applies the rule above to one doorway passage and one scan.
DoorObservation observe_doorway(const map::DoorwayPassage& door, const sim::LidarScan& scan,
                                const DetectorSettings& settings);

/// Distance along the ray (ox, oy) + t (dx, dy), |d| = 1, to segment a-b, or -1 when it
/// misses.
double ray_segment_distance(double ox, double oy, double dx, double dy, const map::Point& a,
                            const map::Point& b);

}  // namespace snav::nav
