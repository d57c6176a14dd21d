// Shortest distances inside one room of any shape: the straight line where it stays in the
// room, else the shortest path through the room's reflex corners (a visibility graph; the
// shortest path in a polygon turns only at its reflex vertices).
#pragma once

#include <boost/geometry/index/rtree.hpp>
#include <vector>

#include "snav/map/room_contour.h"

namespace snav::semantic {

class RoomGeodesic {
 public:
  explicit RoomGeodesic(const map::RoomContour& room);

  /// Length of the shortest path from a to b inside the room. A point outside the room (a
  /// doorway's centre lies in the wall) is first taken to the room's nearest point, and
  /// that step is counted.
  double distance(const map::Point& a, const map::Point& b) const;

 private:
  bool visible(const map::Point& a, const map::Point& b) const;
  map::Point into_room(const map::Point& p, double& step) const;

  using EdgeTree = boost::geometry::index::rtree<map::Segment, boost::geometry::index::rstar<16>>;
  map::Polygon polygon_;
  EdgeTree walls_;                          // every ring edge, for the segment test
  std::vector<map::Point> corners_;         // the reflex corners
  std::vector<std::vector<double>> edges_;  // corner to corner: length, or infinity if hidden
};

}  // namespace snav::semantic
