// The walls and doors of a plan as one solid: their boxes' union, taken in the plan's own
// axes, where Boost.Geometry (without rescaling) does not lose parts of it.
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

/// The union of the elements' boxes (given in the plan's axes), each `grow` metres longer at
/// both ends so that ends that nearly meet do, checked: every box's centre lies in it and its
/// area is at most their sum. Throws sgraph::SceneError naming `file` where Boost.Geometry
/// cannot combine them.
map::MultiPolygon plan_solid(const std::vector<Element>& boxes, double grow,
                             const sgraph::SourceLocation& file);

}  // namespace snav::building
