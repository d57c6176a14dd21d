// A mesh of convex cells over a polygonal free space, the mesh the exact optimum searches.
// CGAL's constrained Delaunay triangulation (exact predicates) cuts the space into triangles
// (every ring edge a mesh edge, no point added: every vertex lies on the boundary and is a
// corner a path may turn at); Hertel and Mehlhorn's greedy merge then drops every diagonal
// whose two cells stay convex without it, longest first. Fewer, larger cells mean fewer
// search nodes: a room's interior becomes a few cells instead of a fan of slivers.
#pragma once

#include <boost/geometry/index/rtree.hpp>
#include <vector>

#include "snav/map/geometry.h"

namespace snav::geometric {

class NavigationMesh {
 public:
  struct Cell {
    std::vector<int> v;       // vertex indices, counter-clockwise, convex (no reflex corner)
    std::vector<int> across;  // cell across edge v[k] -> v[k + 1], or -1 at a wall
  };

  /// Meshes `free`: the inside is what lies within an odd number of its rings, whatever their
  /// orientation (Boost.Geometry's valid polygons are that). `merge` false keeps the
  /// triangles. Crossing or touching rings are handled by CGAL.
  explicit NavigationMesh(const map::MultiPolygon& free, bool merge = true);

  const std::vector<map::Point>& vertices() const { return vertices_; }
  const std::vector<Cell>& cells() const { return cells_; }
  /// Whether a vertex touches a wall (a path may turn there only).
  bool is_corner(int v) const { return corner_[v] != 0; }
  /// Cells with this many open sides (1: a dead end, entered only to reach a goal in it).
  int open_sides(int c) const { return open_sides_[c]; }

  /// Every cell that holds `p`, boundary included: one inside, two on an edge, all those
  /// round a vertex; none outside the free space. Sorted.
  std::vector<int> locate(const map::Point& p) const;

 private:
  using Entry = std::pair<map::Box, int>;
  std::vector<map::Point> vertices_;
  std::vector<char> corner_;
  std::vector<Cell> cells_;
  std::vector<int> open_sides_;
  boost::geometry::index::rtree<Entry, boost::geometry::index::rstar<16>> index_;
};

}  // namespace snav::geometric
