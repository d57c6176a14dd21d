// Scanline filling of polygons into a grid: a cell belongs to a polygon when its centre does.
// Shared by the occupancy export (the free space) and the rooms' label grids.
#pragma once

#include <functional>
#include <vector>

#include "snav/map/geometry.h"

namespace snav::building {

/// Calls `set(x, y)` for every cell of a `width` x `height` grid whose centre (x + 0.5,
/// y + 0.5) lies inside `rings` (grid coordinates), by the even-odd rule: outer rings and
/// their holes together, each cell once.
void fill_rings(const std::vector<std::vector<map::Point>>& rings, int width, int height,
                const std::function<void(int, int)>& set);

/// The rings (outer and holes) of every polygon of `mp`, each point passed through `to_grid`.
std::vector<std::vector<map::Point>> grid_rings(
    const map::MultiPolygon& mp, const std::function<map::Point(const map::Point&)>& to_grid);

}  // namespace snav::building
