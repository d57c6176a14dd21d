// Polyanya (Cui, Harabor and Grastien, IJCAI 2017): the exact Euclidean shortest path
// between two points of a navigation mesh, online and without preprocessing. A search node
// is an interval of a mesh edge with a root, the last corner the path turned at, that sees
// all of it; A* expands nodes across the mesh's convex cells, keeping the root where the interval
// is seen (observable successors) and turning at an interval's end corner where it is not.
#pragma once

#include <optional>
#include <vector>

#include "snav/geometric/navigation_mesh.h"

namespace snav::geometric {

struct MeshPath {
  std::vector<map::Point> points;  // start, the corners turned at, goal
  double length = 0;
  long expanded = 0;  // search nodes taken from the open list
};

/// The shortest path from `start` to `goal` inside the mesh, or nullopt when either lies
/// outside it or no path joins them.
std::optional<MeshPath> polyanya(const NavigationMesh& mesh, const map::Point& start,
                                 const map::Point& goal);

}  // namespace snav::geometric
