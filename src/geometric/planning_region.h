// The part of the map a geometric planner may use: a union of convex pieces (room contours
// and doorway passages), with exact clearance queries and uniform sampling. For the
// restricted modes this is F_R (paper Eq. 2); for plain IRRT* the map's bounding box.
#pragma once

#include <ompl/util/RandomNumbers.h>

#include <set>
#include <vector>

#include "map/global_map.h"

namespace snav::geometric {

class PlanningRegion {
 public:
  /// The rooms `rooms` and the passages of `doorways` (open ones), as one region: where the
  /// robot's centre may go. Clearance is measured to the real walls around it: the region's
  /// rooms, every open doorway of theirs not in `blocked` and the rooms beyond (a disc at a
  /// doorway's centre reaches into the next room). Exact for radii up to `max_radius`.
  static PlanningRegion from_map(const map::GlobalMap& map, const std::vector<sgraph::Id>& rooms,
                                 const std::vector<sgraph::Id>& doorways, double max_radius,
                                 const std::set<sgraph::Id>& blocked = {});
  /// A plain box (sampling only: its clearance is the distance to the box's sides).
  static PlanningRegion from_box(const map::Box& box);

  /// Whether `p` lies in one of the pieces.
  bool contains(const map::Point& p) const;
  /// Distance from `p` to the region's boundary when inside (exact up to max_radius; at
  /// least max_radius beyond it), negative when outside.
  double clearance(const map::Point& p) const;
  /// A point uniformly distributed over the region's area.
  map::Point sample(ompl::RNG& rng) const;

  double area() const { return total_area_; }
  const map::Box& bounds() const { return bounds_; }
  std::size_t piece_count() const { return pieces_.size(); }

 private:
  struct Piece {
    map::Polygon polygon;
    map::Box box;
    double area = 0;
    std::vector<map::Segment> walls;  // boundary of the union near this piece
  };
  std::vector<Piece> pieces_;
  std::vector<double> cumulative_area_;
  double total_area_ = 0;
  double max_radius_ = 0;
  map::Box bounds_;

  void finish();
  int piece_of(const map::Point& p) const;
};

}  // namespace snav::geometric
