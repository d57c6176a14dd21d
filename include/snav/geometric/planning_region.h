// The part of the map a geometric planner may use: a union of convex pieces (room contours,
// the convex cells of a room of any other shape, and doorway passages), with exact clearance
// queries and uniform sampling, each query reading only what lies near it. For the restricted
// modes this is F_R (paper Eq. 2); for plain IRRT* the map's bounding box.
#pragma once

#include <ompl/util/RandomNumbers.h>

#include <set>
#include <vector>

#include "snav/map/global_map.h"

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
  /// Whether the whole segment a-b keeps clearance >= r (exact distance to every wall near
  /// it) and stays in the region (checked every `step` metres). r must be <= max_radius.
  bool segment_clear(const map::Point& a, const map::Point& b, double r, double step) const;
  /// A point uniformly distributed over the region's area.
  map::Point sample(ompl::RNG& rng) const;

  double area() const { return total_area_; }
  const map::Box& bounds() const { return bounds_; }
  std::size_t piece_count() const { return pieces_.size(); }

 private:
  // Plain arrays for the hot path (one validity check per sample and per motion step):
  // convex pieces as half-planes, walls as segments with precomputed directions.
  struct Edge {
    double nx, ny, c;  // inside: nx*x + ny*y + c >= 0
  };
  struct Wall {
    double ax, ay, dx, dy, inv_len2;
  };
  struct Piece {
    map::Polygon polygon;
    map::Box box;
    double area = 0;
    std::vector<Edge> edges;
    // Uniform points by rejection from the box, unless the piece fills too little of it (a
    // sliver of a many-cornered room): then by triangle, picked by area.
    bool by_triangles = false;
    std::vector<double> fan_area;  // cumulative areas of the fan (0, k, k + 1)
  };
  // A uniform grid over the region, for queries whose cost must not grow with the region:
  // each cell lists the walls within max_radius of it and the pieces that meet it (in
  // piece order, so the first holder of a point is found first).
  struct Grid {
    double x0 = 0, y0 = 0, cell = 1;
    int cols = 0, rows = 0;
    std::vector<std::vector<int>> walls, pieces;
    int col(double x) const;
    int row(double y) const;
  };
  std::vector<Piece> pieces_;
  std::vector<Wall> all_walls_;  // every wall of the region once
  std::vector<double> cumulative_area_;
  double total_area_ = 0;
  double max_radius_ = 0;
  map::Box bounds_;
  Grid grid_;

  void finish();
  void index();
  static bool inside(const Piece& q, double x, double y);
  int piece_of(const map::Point& p) const;
};

}  // namespace snav::geometric
