// Outlines of a region of grid cells: rings along the cells' edges, and their simplification.
#pragma once

#include <vector>

#include "snav/map/geometry.h"

namespace snav::building {

/// Clears cells of `mask` until no 2x2 block holds exactly two diagonal cells, so that the
/// region's rings neither touch themselves nor each other at a corner (an invalid polygon).
/// Returns the number of cells cleared.
int separate_corners(std::vector<char>& mask, int width, int height);

/// The rings along the edges of the cells in `mask` (after separate_corners), in lattice
/// coordinates (cell (x, y) spans [x, x+1] x [y, y+1]), open (first point not repeated),
/// straight runs reduced to their two ends. Outer rings run counter-clockwise, holes
/// clockwise.
std::vector<std::vector<map::Point>> trace_rings(const std::vector<char>& mask, int width,
                                                 int height);

/// Signed area of an open ring (positive counter-clockwise).
double signed_area(const std::vector<map::Point>& ring);

/// Douglas-Peucker simplification of an open ring, `tolerance` in the ring's units; keeps at
/// least three points.
std::vector<map::Point> simplify_ring(const std::vector<map::Point>& ring, double tolerance);

}  // namespace snav::building
