#include "building/polygon_raster.h"

#include <algorithm>
#include <cmath>

namespace snav::building {

void fill_rings(const std::vector<std::vector<map::Point>>& rings, int width, int height,
                const std::function<void(int, int)>& set) {
  std::vector<double> xs;
  for (int y = 0; y < height; ++y) {
    const double cy = y + 0.5;
    xs.clear();
    for (const auto& ring : rings) {
      for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
        const map::Point& a = ring[i];
        const map::Point& b = ring[i + 1];
        // Half-open in y, so a vertex on the scanline counts once.
        if ((a.y() <= cy) == (b.y() <= cy)) continue;
        xs.push_back(a.x() + (cy - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x + 0.5 lies in [xs[k], xs[k+1]).
      const int x0 = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int x1 = std::min(width - 1, static_cast<int>(std::ceil(xs[k + 1] - 0.5)) - 1);
      for (int x = x0; x <= x1; ++x) set(x, y);
    }
  }
}

std::vector<std::vector<map::Point>> grid_rings(
    const map::MultiPolygon& mp, const std::function<map::Point(const map::Point&)>& to_grid) {
  std::vector<std::vector<map::Point>> rings;
  auto add = [&](const auto& ring) {
    std::vector<map::Point> r;
    for (const map::Point& p : ring) r.push_back(to_grid(p));
    if (!r.empty() && (r.front().x() != r.back().x() || r.front().y() != r.back().y())) r.push_back(r.front());
    rings.push_back(std::move(r));
  };
  for (const map::Polygon& poly : mp) {
    add(poly.outer());
    for (const auto& inner : poly.inners()) add(inner);
  }
  return rings;
}

}  // namespace snav::building
