// Connected parts of a mask on a grid (row-major, width x height), by 4- or 8-connectivity.
#pragma once

#include <cstddef>
#include <vector>

namespace snav::building {

struct Components {
  std::vector<int> id;             // per cell: its part, 0..count-1, or -1 outside the mask
  std::vector<std::size_t> size;   // cells per part
  std::size_t count() const { return size.size(); }
};

/// Parts numbered in the order of their first cell (row-major).
Components connected_components(const std::vector<char>& mask, int width, int height, bool eight);

/// Per part of `c`: whether it holds a cell on the grid's edge (it is not enclosed).
std::vector<char> touching_edge(const Components& c, int width, int height);

}  // namespace snav::building
