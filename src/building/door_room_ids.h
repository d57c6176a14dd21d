// Which id each room of a wall plan gets from the r1/r2 pairs its doors carry: the file
// names the two rooms a door joins, in no particular order, with no geometry of their own.
#pragma once

#include <cstddef>
#include <set>
#include <vector>

#include "snav/sgraph/scene.h"

namespace snav::building {

/// A door between regions `a` and `b` (indices) that the file says joins rooms r1 and r2.
struct DoorLink {
  std::size_t a = 0, b = 0;
  sgraph::Id r1 = 0, r2 = 0;
};

struct RoomIds {
  std::vector<sgraph::Id> ids;  // per region
  std::vector<bool> fresh;      // the region got a new id (no door, or the doors disagree)
};

/// Assigns each of `regions` an id. A region's candidates are the ids most of its doors name;
/// a region fixed to one id fixes the other end of each of its doors that names it, and so on
/// (constraint propagation); a choice left open (two rooms joined only to each other) takes
/// the smallest free candidate. An id two regions claim stays with the one more doors
/// support. Regions left without an id get fresh_ids(..., named) in index order (`named`:
/// every id the file names, so that a fresh id is never one of the file's).
RoomIds assign_room_ids(std::size_t regions, const std::vector<DoorLink>& links,
                        const std::set<sgraph::Id>& named);

/// `count` ids that `taken` does not hold: one past the largest of `taken` (and of 0) on,
/// where they all fit in 64 bits, else the smallest positive ones it does not hold (a file
/// may name the largest id, and one past it would wrap round).
std::vector<sgraph::Id> fresh_ids(std::size_t count, const std::set<sgraph::Id>& taken);

}  // namespace snav::building
