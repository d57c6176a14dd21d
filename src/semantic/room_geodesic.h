// Shortest distances inside one room of any shape: the straight line where it stays in the
// room, else the shortest path round the room's corners. Two exact methods:
// - Mesh (the default): Polyanya (Cui, Harabor and Grastien, IJCAI 2017) on the room's
//   navigation mesh, the exact optimum's search at radius 0; building and a query cost
//   about the outline's length.
// - VisibilityGraph: Dijkstra over the room's reflex corners (a shortest path in a polygon
//   turns only at its reflex vertices), every pair of them tested for sight when built:
//   cubic along a sawtooth, whose teeth all lie near the segment between two of them. Used
//   where rings touch (a path through the point they share crosses no mesh edge), and as
//   the mesh's check in the tests.
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>

#include "snav/geometric/navigation_mesh.h"
#include "snav/map/room_contour.h"

namespace snav::semantic {

class RoomGeodesic {
 public:
  enum class Method { Mesh, VisibilityGraph };

  /// `Mesh` falls back to `VisibilityGraph` for an outline it cannot cut into triangles.
  explicit RoomGeodesic(const map::RoomContour& room, Method method = Method::Mesh);
  ~RoomGeodesic();

  /// Length of the shortest path from a to b inside the room. A point outside the room (a
  /// doorway's centre lies in the wall) is first taken to the room's nearest point, and
  /// that step is counted.
  double distance(const map::Point& a, const map::Point& b) const;

  /// The method in use.
  Method method() const { return mesh_ ? Method::Mesh : Method::VisibilityGraph; }
  /// Elementary steps taken so far (walls, corners and search nodes read), building and
  /// querying: how the work grows with the outline, told by numbers that repeat exactly,
  /// where times would not.
  std::size_t steps() const { return steps_.load(std::memory_order_relaxed); }

  // Defined in room_geodesic.cc, where the search reads it.
  struct VisibilityGraph;  // the reflex corners and their mutual sight lengths

 private:
  map::Point into_room(const map::Point& p, double& step, std::size_t& steps) const;
  double mesh_distance(const map::Point& a, const map::Point& b, std::size_t& steps) const;
  double graph_distance(const map::Point& a, const map::Point& b, std::size_t& steps) const;

  map::Polygon polygon_;
  std::unique_ptr<const geometric::NavigationMesh> mesh_;
  std::unique_ptr<const VisibilityGraph> graph_;
  mutable std::atomic<std::size_t> steps_{0};
};

}  // namespace snav::semantic
