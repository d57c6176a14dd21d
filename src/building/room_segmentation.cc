#include "snav/building/room_segmentation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

#include "building/grid_components.h"

namespace snav::building {
namespace {

constexpr double kFar = 1e20;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("segmentation setting " + what);
}

// Squared distance transform of a sampled function in 1D (Felzenszwalb and Huttenlocher).
void edt_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
            std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -kFar;
  z[1] = kFar;
  for (int q = 1; q < n; ++q) {
    // z[0] = -kFar bounds the search: s is always above it.
    double s = 0;
    while (true) {
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * (q - v[k]));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kFar;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

// Euclidean distance, in cells, from each open cell's centre to the nearest closed cell's
// centre; beyond the grid's edge counts as closed.
std::vector<double> distance_to_obstacles(const std::vector<char>& open, int w, int h) {
  const int W = w + 2, H = h + 2;
  std::vector<double> g(static_cast<std::size_t>(W) * H, 0.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (open[static_cast<std::size_t>(y) * w + x]) g[static_cast<std::size_t>(y + 1) * W + x + 1] = kFar;
  const int n = std::max(W, H);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int y = 0; y < H; ++y) {
    f.resize(W);
    d.resize(W);
    for (int x = 0; x < W; ++x) f[x] = g[static_cast<std::size_t>(y) * W + x];
    edt_1d(f, d, v, z);
    for (int x = 0; x < W; ++x) g[static_cast<std::size_t>(y) * W + x] = d[x];
  }
  for (int x = 0; x < W; ++x) {
    f.resize(H);
    d.resize(H);
    for (int y = 0; y < H; ++y) f[y] = g[static_cast<std::size_t>(y) * W + x];
    edt_1d(f, d, v, z);
    for (int y = 0; y < H; ++y) g[static_cast<std::size_t>(y) * W + x] = d[y];
  }
  std::vector<double> out(open.size(), 0.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      out[static_cast<std::size_t>(y) * w + x] = std::sqrt(g[static_cast<std::size_t>(y + 1) * W + x + 1]);
  return out;
}

// Free cells, with obstacles smaller than `min_obstacle_cells` that do not touch the grid's
// edge cleared: salt noise and chair legs would cut the distance transform to pieces.
std::vector<char> open_cells(const OccupancyMap& m, double min_obstacle_cells) {
  std::vector<char> open(m.cells.size()), closed(m.cells.size());
  for (std::size_t k = 0; k < m.cells.size(); ++k) {
    open[k] = m.cells[k] == kFree;
    closed[k] = !open[k];
  }
  const Components obstacles = connected_components(closed, m.width, m.height, true);
  const std::vector<char> touches_edge = touching_edge(obstacles, m.width, m.height);
  for (std::size_t k = 0; k < open.size(); ++k) {
    const int id = obstacles.id[k];
    if (id >= 0 && !touches_edge[id] && obstacles.size[id] < min_obstacle_cells) open[k] = 1;
  }
  return open;
}

struct Seeds {
  double level = 0;
  std::vector<int> label;  // per cell: seed 1..n, 0 none
  int count = 0;
};

// The lowest distance level with the most parts of a room's size. A part at level t stands
// for the room it will grow back into: its area is estimated as the part widened by t
// (Steiner's formula, area + perimeter t + pi t^2), so that a small room whose core is
// tiny at the level still counts.
Seeds choose_seeds(const std::vector<double>& dist, const OccupancyMap& m,
                   const SegmentationSettings& s) {
  const double r = m.resolution;
  const double step = s.level_step > 0 ? s.level_step : 0.5 * r;
  const double top = *std::max_element(dist.begin(), dist.end()) * r;
  Seeds best;
  int best_count = -1;
  std::vector<char> mask(dist.size());
  for (double t = step; t < top; t += step) {
    for (std::size_t k = 0; k < dist.size(); ++k) mask[k] = dist[k] * r > t;
    const Components c = connected_components(mask, m.width, m.height, false);
    std::vector<double> perimeter(c.count(), 0.0);
    for (int y = 0; y < m.height; ++y) {
      for (int x = 0; x < m.width; ++x) {
        const std::size_t k = static_cast<std::size_t>(y) * m.width + x;
        if (!mask[k]) continue;
        const bool sides[4] = {x == 0 || !mask[k - 1], x + 1 == m.width || !mask[k + 1],
                               y == 0 || !mask[k - m.width], y + 1 == m.height || !mask[k + m.width]};
        for (bool side : sides) perimeter[c.id[k]] += side ? r : 0.0;
      }
    }
    std::vector<int> seed_of(c.count(), 0);
    int rooms = 0, seeds = 0;
    for (std::size_t p = 0; p < c.count(); ++p) {
      const double area = c.size[p] * r * r + perimeter[p] * t + M_PI * t * t;
      if (area >= s.min_room_area) seed_of[p] = ++seeds;
      if (area >= s.min_room_area && area <= s.max_room_area) ++rooms;
    }
    if (rooms > best_count) {
      best_count = rooms;
      best.level = t;
      best.count = seeds;
      best.label.assign(dist.size(), 0);
      for (std::size_t k = 0; k < dist.size(); ++k)
        if (c.id[k] >= 0) best.label[k] = seed_of[c.id[k]];
    }
  }
  if (best.label.empty()) best.label.assign(dist.size(), 0);
  return best;
}

// Grows the labels over the open cells as wavefronts of equal speed (Dijkstra over the
// 8-neighbourhood; a diagonal step only between two open cells, so no front slips through
// a wall drawn as a diagonal staircase).
void grow(std::vector<int>& label, const std::vector<char>& open, int w, int h) {
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  std::vector<double> cost(label.size(), kFar);
  for (std::size_t k = 0; k < label.size(); ++k) {
    if (label[k] > 0) {
      cost[k] = 0;
      queue.emplace(0.0, k);
    }
  }
  while (!queue.empty()) {
    const auto [c, k] = queue.top();
    queue.pop();
    if (c > cost[k]) continue;
    const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
        if (!open[n]) continue;
        if (dx != 0 && dy != 0 &&
            (!open[static_cast<std::size_t>(y) * w + nx] || !open[static_cast<std::size_t>(ny) * w + x]))
          continue;
        const double nc = c + ((dx != 0 && dy != 0) ? M_SQRT2 : 1.0);
        if (nc < cost[n]) {
          cost[n] = nc;
          label[n] = label[k];
          queue.emplace(nc, n);
        }
      }
    }
  }
}

// One stretch of cells where two labels touch (4-neighbours), both sides' cells.
struct Contact {
  int a = 0, b = 0;  // a < b
  std::vector<std::size_t> cells;
  double width = 0;  // m
  double gx = 0, gy = 0;
};

std::vector<Contact> contacts(const std::vector<int>& label, const std::vector<double>& dist,
                              int w, int h, double r) {
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_pair;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      const int a = label[k];
      if (a <= 0) continue;
      for (const std::size_t n : {x + 1 < w ? k + 1 : k, y + 1 < h ? k + w : k}) {
        const int b = label[n];
        if (b <= 0 || b == a) continue;
        auto& cells = by_pair[{std::min(a, b), std::max(a, b)}];
        cells.push_back(k);
        cells.push_back(n);
      }
    }
  }
  std::vector<Contact> out;
  std::vector<char> mark(label.size(), 0);
  for (auto& [pair, cells] : by_pair) {
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    for (std::size_t k : cells) mark[k] = 1;
    // Stretches: 8-connected runs of the pair's contact cells.
    for (std::size_t start : cells) {
      if (mark[start] != 1) continue;
      Contact c;
      c.a = pair.first;
      c.b = pair.second;
      std::vector<std::size_t> stack = {start};
      mark[start] = 2;
      double peak = 0;
      while (!stack.empty()) {
        const std::size_t k = stack.back();
        stack.pop_back();
        c.cells.push_back(k);
        peak = std::max(peak, dist[k]);
        const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
        c.gx += x + 0.5;
        c.gy += y + 0.5;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
            if (mark[n] == 1) {
              mark[n] = 2;
              stack.push_back(n);
            }
          }
        }
      }
      c.gx /= c.cells.size();
      c.gy /= c.cells.size();
      c.width = 2.0 * peak * r;
      out.push_back(std::move(c));
    }
    for (std::size_t k : cells) mark[k] = 0;
  }
  return out;
}

int find(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

}  // namespace

void SegmentationSettings::validate() const {
  require(std::isfinite(min_room_area) && min_room_area > 0,
          "min_room_area must be > 0 m^2 (got " + std::to_string(min_room_area) + ")");
  require(std::isfinite(max_room_area) && max_room_area > min_room_area,
          "max_room_area must be finite and > min_room_area (got " + std::to_string(max_room_area) + ")");
  require(std::isfinite(min_door_width) && min_door_width > 0,
          "min_door_width must be > 0 m (got " + std::to_string(min_door_width) + ")");
  require(std::isfinite(max_door_width) && max_door_width > min_door_width,
          "max_door_width must be finite and > min_door_width (got " + std::to_string(max_door_width) + ")");
  require(std::isfinite(min_obstacle_area) && min_obstacle_area >= 0,
          "min_obstacle_area must be >= 0 m^2 (got " + std::to_string(min_obstacle_area) + ")");
  require(std::isfinite(level_step) && level_step >= 0,
          "level_step must be >= 0 m, 0 for half a cell (got " + std::to_string(level_step) + ")");
}

Segmentation segment_rooms(const OccupancyMap& m, const SegmentationSettings& s) {
  s.validate();
  const int w = m.width, h = m.height;
  const double r = m.resolution, cell_area = r * r;
  const std::vector<char> open = open_cells(m, s.min_obstacle_area / cell_area);
  const std::vector<double> dist = distance_to_obstacles(open, w, h);

  Segmentation out;
  Seeds seeds = choose_seeds(dist, m, s);
  out.level = seeds.level;
  out.seeds = seeds.count;
  std::vector<int>& label = seeds.label;
  int next = seeds.count;

  // Free parts without a seed: a room by itself when big enough (too narrow for the level,
  // but walled off), else dropped.
  const Components parts = connected_components(open, w, h, false);
  std::vector<char> seeded(parts.count(), 0);
  for (std::size_t k = 0; k < label.size(); ++k)
    if (label[k] > 0) seeded[parts.id[k]] = 1;
  std::vector<int> own_label(parts.count(), 0);
  std::vector<DroppedCells> too_small(parts.count());
  for (std::size_t p = 0; p < parts.count(); ++p) {
    if (seeded[p]) continue;
    if (parts.size[p] * cell_area >= s.min_room_area) own_label[p] = ++next;
  }
  for (std::size_t k = 0; k < label.size(); ++k) {
    const int p = parts.id[k];
    if (p < 0 || seeded[p]) continue;
    if (own_label[p] > 0) {
      label[k] = own_label[p];
    } else {
      too_small[p].cells.push_back(k);
    }
  }
  for (DroppedCells& d : too_small) {
    if (d.cells.empty()) continue;
    if (d.cells.size() * cell_area >= s.min_obstacle_area) {
      out.dropped.push_back(std::move(d));
    } else {
      ++out.specks;
      out.speck_area += d.cells.size() * cell_area;
    }
  }
  grow(label, open, w, h);

  // Seeds that met along an opening wider than a door are one room; repeat until no stretch
  // between two rooms is that wide.
  std::vector<Contact> stretches;
  while (true) {
    stretches = contacts(label, dist, w, h, r);
    std::vector<int> parent(next + 1);
    std::iota(parent.begin(), parent.end(), 0);
    bool joined = false;
    for (const Contact& c : stretches) {
      if (c.width <= s.max_door_width) continue;
      const int a = find(parent, c.a), b = find(parent, c.b);
      if (a == b) continue;
      parent[std::max(a, b)] = std::min(a, b);
      ++out.merged;
      joined = true;
    }
    if (!joined) break;
    for (int& l : label)
      if (l > 0) l = find(parent, l);
  }

  // Doorways: stretches of a door's width. The rooms they join to the largest group (by
  // area) stay; the others no doorway reaches.
  std::vector<const Contact*> doors;
  for (const Contact& c : stretches)
    if (c.width >= s.min_door_width) doors.push_back(&c);
  std::vector<double> area(next + 1, 0.0);
  for (int l : label)
    if (l > 0) area[l] += cell_area;
  std::vector<int> group(next + 1);
  std::iota(group.begin(), group.end(), 0);
  for (const Contact* d : doors) {
    const int a = find(group, d->a), b = find(group, d->b);
    if (a != b) group[std::max(a, b)] = std::min(a, b);
  }
  std::vector<double> group_area(next + 1, 0.0);
  for (int l = 1; l <= next; ++l) group_area[find(group, l)] += area[l];
  const int main_group =
      static_cast<int>(std::max_element(group_area.begin(), group_area.end()) - group_area.begin());
  std::vector<DroppedCells> unreached(next + 1);
  for (std::size_t k = 0; k < label.size(); ++k) {
    const int l = label[k];
    if (l > 0 && !s.keep_unreached && find(group, l) != main_group) {
      unreached[l].why = DroppedRegion::Why::Unreached;
      unreached[l].cells.push_back(k);
      label[k] = 0;
    }
  }
  for (DroppedCells& d : unreached)
    if (!d.cells.empty()) out.dropped.push_back(std::move(d));

  // Rooms numbered in reading order, from the image's top-left.
  std::vector<int> renumber(next + 1, 0);
  out.labels = LabelGrid(w, h);
  for (int y = h - 1; y >= 0; --y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      const int l = label[k];
      if (l <= 0) continue;
      if (renumber[l] == 0) {
        renumber[l] = ++out.rooms;
        if (area[l] > s.max_room_area) ++out.large_rooms;
      }
      out.labels.cells[k] = renumber[l];
    }
  }
  for (const Contact* d : doors) {
    const int a = renumber[d->a], b = renumber[d->b];
    if (a == 0 || b == 0) continue;
    out.doorways.push_back({std::min(a, b), std::max(a, b), d->gx, d->gy, d->width});
  }
  std::sort(out.doorways.begin(), out.doorways.end(), [](const SegmentedDoorway& p, const SegmentedDoorway& q) {
    return std::tie(p.room1, p.room2, p.gy, p.gx) < std::tie(q.room1, q.room2, q.gy, q.gx);
  });
  return out;
}

}  // namespace snav::building
