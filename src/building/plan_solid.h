// The walls and doors of a plan as one solid: their boxes' union, taken in the plan's own
// axes, on an integer grid where overlapping and touching edges are exact.
#pragma once

#include <vector>

#include "snav/building/bim_walls.h"
#include "snav/map/geometry.h"
#include "snav/sgraph/scene.h"

namespace snav::building {

/// The plan's own axes: the direction most of its wall length shares (modulo 90 degrees),
/// averaged over the walls that share it. Where rotated edges almost coincide, Boost.Geometry
/// can lose whole parts of a union; in these axes, on a micrometre grid, the edges that
/// should be parallel to an axis are exactly so.
class PlanFrame {
 public:
  explicit PlanFrame(const std::vector<Element>& walls);
  /// The element with its corner and normal turned into the plan's axes.
  Element to_local(Element e) const;
  map::Point to_world(const map::Point& p) const;
  map::Polygon to_world(const map::Polygon& p) const;

 private:
  map::Point turn(const map::Point& p, double s) const;
  double c_ = 1, s_ = 0;
};

/// Exact overlays of a plan's polygons, on an integer grid (Boost.Polygon's scanline). Without
/// rescaling, Boost.Geometry fails on, or silently loses parts of, the many edges of a plan's
/// boxes that overlap or touch (walls that overlap at the corners of a grid of rooms).
class PlanGrid {
 public:
  /// A grid for points within `extent`: the finest of 1, 10 or 100 micrometres whose
  /// coordinates about the extent's centre stay well within 32-bit integers.
  explicit PlanGrid(const map::Box& extent);
  map::MultiPolygon union_of(const std::vector<map::Polygon>& parts) const;
  map::MultiPolygon difference(const map::Polygon& a, const map::MultiPolygon& b) const;
  map::MultiPolygon intersection(const map::MultiPolygon& a, const map::Polygon& b) const;

  double step() const { return 1 / scale_; }
  int to_grid(double v, double origin) const;
  double x(int i) const { return ox_ + i / scale_; }
  double y(int i) const { return oy_ + i / scale_; }
  double ox() const { return ox_; }
  double oy() const { return oy_; }

 private:
  double ox_ = 0, oy_ = 0, scale_ = 1e6;
};

struct PlanSolid {
  PlanGrid grid;
  map::MultiPolygon solid;
};

/// The union of the elements' boxes (given in the plan's axes), each `grow` metres longer at
/// both ends so that ends that nearly meet do, on a grid that also holds `margin` metres
/// around them; checked: every box's centre lies in it and its area is at most their sum.
/// Throws sgraph::SceneError naming `file` where the boxes cannot be combined.
PlanSolid plan_solid(const std::vector<Element>& boxes, double grow, double margin,
                     const sgraph::SourceLocation& file);

}  // namespace snav::building
