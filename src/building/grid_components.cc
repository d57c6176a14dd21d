#include "building/grid_components.h"

namespace snav::building {

Components connected_components(const std::vector<char>& mask, int width, int height, bool eight) {
  Components c;
  c.id.assign(mask.size(), -1);
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < mask.size(); ++start) {
    if (!mask[start] || c.id[start] >= 0) continue;
    const int part = static_cast<int>(c.size.size());
    c.size.push_back(0);
    c.id[start] = part;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      ++c.size.back();
      const int x = static_cast<int>(k % width), y = static_cast<int>(k / width);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const std::size_t n = static_cast<std::size_t>(ny) * width + nx;
          if (mask[n] && c.id[n] < 0) {
            c.id[n] = part;
            stack.push_back(n);
          }
        }
      }
    }
  }
  return c;
}

std::vector<char> touching_edge(const Components& c, int width, int height) {
  std::vector<char> out(c.count(), 0);
  auto mark = [&](int x, int y) {
    const int id = c.id[static_cast<std::size_t>(y) * width + x];
    if (id >= 0) out[id] = 1;
  };
  for (int x = 0; x < width; ++x) {
    mark(x, 0);
    mark(x, height - 1);
  }
  for (int y = 0; y < height; ++y) {
    mark(0, y);
    mark(width - 1, y);
  }
  return out;
}

}  // namespace snav::building
