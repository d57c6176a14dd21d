// The plane geometry of the exact optimum's mesh search, with one tolerance: points closer
// than kPointTolerance are one point, and a point that close to a line lies on it.
#pragma once

#include "snav/map/geometry.h"

namespace snav::geometric {

/// Metres: far below any map's precision, far above double rounding on building-sized maps.
inline constexpr double kPointTolerance = 1e-9;

/// Twice the signed area of triangle o, a, b (positive when b lies left of o -> a).
inline double cross(const map::Point& o, const map::Point& a, const map::Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// +1 when `p` lies left of the directed line a -> b, -1 right, 0 within kPointTolerance of
/// it (or when a and b are one point).
int orientation(const map::Point& a, const map::Point& b, const map::Point& p);

bool same_point(const map::Point& a, const map::Point& b);

double distance(const map::Point& a, const map::Point& b);

/// Where the line through r and p meets segment a-b, clamped to the segment.
map::Point line_meets_segment(const map::Point& r, const map::Point& p, const map::Point& a,
                              const map::Point& b);

/// `p` mirrored across the line through a and b.
map::Point reflect(const map::Point& p, const map::Point& a, const map::Point& b);

/// The length of the shortest way r -> (a point of segment l-r2) -> g: straight when the line
/// r-g crosses the segment (g mirrored first when it lies on r's side), else by the nearer end.
/// Polyanya's heuristic for a node (root r, interval l-r2) and goal g.
double distance_through(const map::Point& root, const map::Point& l, const map::Point& r,
                        const map::Point& goal);

}  // namespace snav::geometric
