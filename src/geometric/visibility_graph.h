// A second, independent way to the exact optimum (exact_optimum.h): a visibility graph over
// the reflex vertices of the same shrunk free space, every pair tested. Quadratic in the
// vertices, so for small maps: the tests hold the mesh search to it.
#pragma once

#include <boost/geometry/index/rtree.hpp>
#include <optional>
#include <vector>

#include "snav/map/geometry.h"

namespace snav::geometric {

class VisibilityGraph {
 public:
  /// The free space is shrunk as shrink_free_space does.
  VisibilityGraph(const map::MultiPolygon& free_space, double radius, int points_per_circle = 32);

  /// Shortest collision-free path length from `start` to `goal` (both must have clearance),
  /// or nullopt when none exists. `path`, when given, receives the vertices.
  std::optional<double> shortest(const map::Point& start, const map::Point& goal,
                                 std::vector<map::Point>* path = nullptr) const;

  /// Whether the straight segment a-b stays in the shrunk free space, boundary included: it
  /// may run along an edge or touch a vertex, not cross a wall between two pieces of the
  /// space. (Through a single point where two pieces touch it counts as visible, where the
  /// mesh search does not pass: maps built from rooms do not pinch so.)
  bool visible(const map::Point& a, const map::Point& b) const;
  /// Whether `p` lies in the shrunk free space (has clearance >= radius), boundary included.
  bool has_clearance(const map::Point& p) const;

  const map::MultiPolygon& shrunk() const { return shrunk_; }
  std::size_t vertex_count() const { return vertices_.size(); }

 private:
  using SegmentTree =
      boost::geometry::index::rtree<map::Segment, boost::geometry::index::rstar<16>>;
  map::MultiPolygon shrunk_;
  SegmentTree boundary_;
  double max_x_ = 0;
  struct Vertex {
    map::Point p, prev, next;  // the reflex vertex and its ring neighbours
  };
  std::vector<Vertex> vertices_;
  bool leaves_inward(const Vertex& v, const map::Point& towards) const;
  std::vector<std::vector<std::pair<int, double>>> adjacency_;
};

}  // namespace snav::geometric
