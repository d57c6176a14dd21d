// The exact shortest path for a disc robot: the free space shrunk by the radius (a
// Boost.Geometry buffer with round joins), and a visibility graph over its reflex vertices.
// Every planned path reports its ratio to this optimum.
#pragma once

#include <boost/geometry/index/rtree.hpp>
#include <optional>
#include <vector>

#include "map/geometry.h"

namespace snav::geometric {

class VisibilityGraph {
 public:
  /// `points_per_circle` sets how finely the round joins approximate the arcs around
  /// corners. The arc's points lie on the circle and its chords inside it, so the shrunk
  /// space is a hair too large and the optimum is never longer than the true one; with 64
  /// points a 0.2 m arc's chords are within 0.2 * (1 - cos(pi/64)) = 0.24 mm of it.
  VisibilityGraph(const map::MultiPolygon& free_space, double radius, int points_per_circle = 64);

  /// Shortest collision-free path length from `start` to `goal` (both must have clearance),
  /// or nullopt when none exists. `path`, when given, receives the vertices.
  std::optional<double> shortest(const map::Point& start, const map::Point& goal,
                                 std::vector<map::Point>* path = nullptr) const;

  /// Whether the straight segment a-b stays in the shrunk free space.
  bool visible(const map::Point& a, const map::Point& b) const;
  /// Whether `p` lies in the shrunk free space (has clearance >= radius).
  bool has_clearance(const map::Point& p) const;

  const map::MultiPolygon& shrunk() const { return shrunk_; }
  std::size_t vertex_count() const { return vertices_.size(); }

 private:
  using SegmentTree =
      boost::geometry::index::rtree<map::Segment, boost::geometry::index::rstar<16>>;
  map::MultiPolygon shrunk_;
  SegmentTree boundary_;
  struct Vertex {
    map::Point p, prev, next;  // the reflex vertex and its ring neighbours
  };
  std::vector<Vertex> vertices_;
  bool leaves_inward(const Vertex& v, const map::Point& towards) const;
  bool no_crossing(const map::Point& a, const map::Point& b) const;
  std::vector<std::vector<std::pair<int, double>>> adjacency_;
};

}  // namespace snav::geometric
