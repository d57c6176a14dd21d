// The yardstick: the exact shortest path for a disc robot. The free space is shrunk by the
// radius (a Boost.Geometry buffer with round joins), triangulated, and searched with
// Polyanya; every planned path reports its ratio to this optimum.
#pragma once

#include <optional>
#include <vector>

#include "snav/geometric/navigation_mesh.h"
#include "snav/map/geometry.h"

namespace snav::geometric {

/// The points whose disc of `radius` lies in `free`. The round joins' arcs are drawn with
/// `points_per_circle` points on the circle and chords inside it, so the shrunk space is a
/// hair too large and the optimum is never longer than the true one. With 32 points a 0.2 m
/// arc's chords come within 0.2 (1 - cos(pi/32)) = 0.96 mm of the corner, and a path that
/// wraps a corner is at most 0.2 (1 - sin(pi/32) / (pi/32)) = 0.32 mm per radian turned
/// shorter than the true one. Finer arcs cost search time: 64 points made four times the
/// search nodes on a 1,024-room grid (BENCHMARKS.md, "The yardstick: the exact optimum").
map::MultiPolygon shrink_free_space(const map::MultiPolygon& free, double radius,
                                    int points_per_circle = 32);

class ExactOptimum {
 public:
  /// Throws std::invalid_argument for a negative radius or fewer than 8 points per circle.
  ExactOptimum(const map::MultiPolygon& free_space, double radius, int points_per_circle = 32);

  /// Shortest collision-free path length from `start` to `goal`, or nullopt when either has
  /// less clearance than the radius or no path joins them. `path`, when given, receives the
  /// polyline (start, the corners it turns at, goal).
  std::optional<double> shortest(const map::Point& start, const map::Point& goal,
                                 std::vector<map::Point>* path = nullptr) const;
  /// Whether `p` lies in the shrunk free space (has clearance >= radius).
  bool has_clearance(const map::Point& p) const { return !mesh_.locate(p).empty(); }

  const map::MultiPolygon& shrunk() const { return shrunk_; }
  const NavigationMesh& mesh() const { return mesh_; }

 private:
  map::MultiPolygon shrunk_;
  NavigationMesh mesh_;
};

}  // namespace snav::geometric
