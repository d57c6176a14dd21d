#include "snav/building/room_segmentation.h"

#include <algorithm>
#include <cstdint>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include "building/grid_components.h"
#include "snav/map/signed_distance_field.h"

namespace snav::building {
namespace {

constexpr double kFar = 1e20;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("segmentation setting " + what);
}

// Euclidean distance, in cells, from each open cell's centre to the nearest closed cell's
// centre; beyond the grid's edge counts as closed.
std::vector<double> distance_to_obstacles(const std::vector<char>& open, int w, int h) {
  const int W = w + 2, H = h + 2;
  std::vector<double> g(static_cast<std::size_t>(W) * H, 0.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (open[static_cast<std::size_t>(y) * w + x]) g[static_cast<std::size_t>(y + 1) * W + x + 1] = kFar;
  // Rows, then columns: the 1D transform along `lines` lines of `count` cells, `stride` apart.
  std::vector<double> f, z, d;
  std::vector<int> v;
  auto pass = [&](int lines, int count, std::size_t line_step, std::size_t stride) {
    f.resize(count);
    for (int l = 0; l < lines; ++l) {
      for (int i = 0; i < count; ++i) f[i] = g[l * line_step + i * stride];
      map::distance_transform_1d(f, z, v, d);
      for (int i = 0; i < count; ++i) g[l * line_step + i * stride] = d[i];
    }
  };
  pass(H, W, W, 1);
  pass(W, H, 1, W);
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

// Seeds by the distance transform, part by part. Bormann et al. take the one level that
// gives the most room-sized parts over the whole map; here each part of the free space goes
// up the levels on its own until it splits into two or more room-sized parts (each then goes
// on alone) or stops being room-sized (it is then one room's seed). One level for the whole
// map cannot serve both a 1.5 m corridor next to a 1.2 m doorway (parted above 0.6 m, gone
// above 0.75 m) and a room that its column splits above 0.65 m; a level per part can.
class SeedFinder {
 public:
  SeedFinder(const std::vector<double>& dist, const OccupancyMap& m, const SegmentationSettings& s)
      : label(dist.size(), 0), dist_(dist), m_(m), s_(s), member_(dist.size(), 0) {
    step_ = s.level_step > 0 ? s.level_step : 0.5 * m.resolution;
  }

  // `cells`: a 4-connected part of the cells farther than `t` from the obstacles.
  void from(const std::vector<std::size_t>& cells, double t) {
    std::vector<std::size_t> search = cells;
    for (double u = t + step_;; u += step_) {
      std::vector<std::vector<std::size_t>> sized;
      for (std::vector<std::size_t>& p : parts_above(search, u))
        if (room_sized(p, u)) sized.push_back(std::move(p));
      if (sized.size() >= 2) {
        highest_split = std::max(highest_split, u);
        for (const auto& p : sized) from(p, u);
        return;
      }
      if (sized.empty()) break;
      search = std::move(sized[0]);
    }
    ++count;
    for (std::size_t k : cells) label[k] = count;
  }

  std::vector<int> label;  // per cell: seed 1..count, 0 none
  int count = 0;
  double highest_split = 0;

 private:
  // The 4-connected parts of the cells of `cells` farther than `t` from the obstacles.
  std::vector<std::vector<std::size_t>> parts_above(const std::vector<std::size_t>& cells, double t) {
    const unsigned in = ++epoch_, done = ++epoch_;
    for (std::size_t k : cells)
      if (dist_[k] * m_.resolution > t) member_[k] = in;
    std::vector<std::vector<std::size_t>> parts;
    for (std::size_t start : cells) {
      if (member_[start] != in) continue;
      parts.emplace_back();
      std::vector<std::size_t> stack = {start};
      member_[start] = done;
      while (!stack.empty()) {
        const std::size_t k = stack.back();
        stack.pop_back();
        parts.back().push_back(k);
        for (std::size_t n : neighbours(k))
          if (member_[n] == in) {
            member_[n] = done;
            stack.push_back(n);
          }
      }
    }
    return parts;
  }

  // Whether a part at level t stands for a room: its area widened by t (Steiner's formula,
  // area + perimeter t + pi t^2, the room it grows back into) reaches min_room_area, it is
  // more than a sliver (a twentieth of that) by itself, and it outlasts the level by half
  // of min_narrowing (its widest disc that much wider than the opening it was parted at):
  // the ridge of a corridor, about to vanish, breaks into bumps at its doorways.
  bool room_sized(const std::vector<std::size_t>& part, double t) {
    const double r = m_.resolution, area = part.size() * r * r;
    if (area < kCoreShare * s_.min_room_area) return false;
    double top = 0;
    for (std::size_t k : part) top = std::max(top, dist_[k] * r);
    if (top - t < std::max(0.5 * s_.min_narrowing, r)) return false;
    const unsigned mark = ++epoch_;
    for (std::size_t k : part) member_[k] = mark;
    double perimeter = 0;
    for (std::size_t k : part)
      for (std::size_t n : neighbours(k)) perimeter += member_[n] == mark && n != k ? 0.0 : r;
    return area + perimeter * t + M_PI * t * t >= s_.min_room_area;
  }

  // The 4-neighbours of cell k inside the grid (k itself standing in for those outside).
  std::array<std::size_t, 4> neighbours(std::size_t k) const {
    const int w = m_.width, x = static_cast<int>(k % w), y = static_cast<int>(k / w);
    return {x > 0 ? k - 1 : k, x + 1 < w ? k + 1 : k, y > 0 ? k - w : k, y + 1 < m_.height ? k + w : k};
  }

  static constexpr double kCoreShare = 0.05;
  const std::vector<double>& dist_;
  const OccupancyMap& m_;
  const SegmentationSettings& s_;
  double step_ = 0;
  std::vector<unsigned> member_;
  unsigned epoch_ = 0;
};

// Grows the labels over the open cells by flooding from the seeds downhill in the distance
// transform (a marker watershed: the cell farthest from the obstacles first, ties in the
// order reached), so that two rooms meet where the free space is narrowest between them, at
// a doorway's jambs, even when one seed sits at a higher level than the other. Steps go to
// the 8 neighbours, a diagonal one only between two open cells, so that no flood slips
// through a wall drawn as a diagonal staircase.
void grow(std::vector<int>& label, const std::vector<char>& open, const std::vector<double>& dist,
          int w, int h) {
  using Item = std::tuple<double, std::int64_t, std::size_t, int>;  // distance, -order, cell, label
  std::priority_queue<Item> queue;
  std::vector<char> queued(label.size(), 0);
  std::int64_t order = 0;
  auto push_neighbours = [&](std::size_t k, int l) {
    const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
        if (!open[n] || queued[n] || label[n] > 0) continue;
        if (dx != 0 && dy != 0 &&
            (!open[static_cast<std::size_t>(y) * w + nx] || !open[static_cast<std::size_t>(ny) * w + x]))
          continue;
        queued[n] = 1;
        queue.emplace(dist[n], -(order++), n, l);
      }
    }
  };
  for (std::size_t k = 0; k < label.size(); ++k)
    if (label[k] > 0) push_neighbours(k, label[k]);
  while (!queue.empty()) {
    const auto [d, o, k, l] = queue.top();
    queue.pop();
    label[k] = l;
    push_neighbours(k, l);
  }
}

// One stretch of cells where two labels touch (4-neighbours), both sides' cells.
struct Contact {
  int a = 0, b = 0;  // a < b
  std::vector<std::size_t> cells;
  double width = 0;  // m
  double gx = 0, gy = 0;
  double ux = 1, uy = 0;  // along the stretch
  std::set<int> islands;  // free-standing obstacles its ends meet
};

// Obstacles standing free in the free space (a column, a table, or a piece of wall between
// doorways), unlike the walls that reach the grid's edge: per cell, its island or -1.
struct Islands {
  std::vector<int> id;
  int count = 0;
};

Islands islands(const std::vector<char>& open, int w, int h) {
  std::vector<char> closed(open.size());
  for (std::size_t k = 0; k < open.size(); ++k) closed[k] = !open[k];
  const Components parts = connected_components(closed, w, h, true);
  const std::vector<char> walls = touching_edge(parts, w, h);
  std::vector<int> number(parts.count(), -1);
  Islands out;
  for (std::size_t p = 0; p < parts.count(); ++p)
    if (!walls[p]) number[p] = out.count++;
  out.id.assign(open.size(), -1);
  for (std::size_t k = 0; k < open.size(); ++k)
    if (parts.id[k] >= 0) out.id[k] = number[parts.id[k]];
  return out;
}

// Per island, the labels of the cells around it.
std::vector<std::set<int>> labels_around(const Islands& isl, const std::vector<int>& label, int w, int h) {
  std::vector<std::set<int>> out(isl.count);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int i = isl.id[static_cast<std::size_t>(y) * w + x];
      if (i < 0) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int l = label[static_cast<std::size_t>(ny) * w + nx];
          if (l > 0) out[i].insert(l);
        }
    }
  return out;
}

std::vector<Contact> contacts(const std::vector<int>& label, const std::vector<double>& dist,
                              const Islands& isl, int w, int h, double r) {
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
            if (isl.id[n] >= 0) c.islands.insert(isl.id[n]);
            if (mark[n] == 1) {
              mark[n] = 2;
              stack.push_back(n);
            }
          }
        }
      }
      c.gx /= c.cells.size();
      c.gy /= c.cells.size();
      // Its direction: the principal axis of its cells.
      double sxx = 0, syy = 0, sxy = 0;
      for (std::size_t k : c.cells) {
        const double dx = static_cast<double>(k % w) + 0.5 - c.gx, dy = static_cast<double>(k / w) + 0.5 - c.gy;
        sxx += dx * dx;
        syy += dy * dy;
        sxy += dx * dy;
      }
      const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
      c.ux = std::cos(angle);
      c.uy = std::sin(angle);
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
  require(std::isfinite(min_narrowing) && min_narrowing >= 0,
          "min_narrowing must be >= 0 m (got " + std::to_string(min_narrowing) + ")");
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
  // Every free part of a room's size has at least one seed; smaller ones are dropped.
  SeedFinder seeds(dist, m, s);
  const Components parts = connected_components(open, w, h, false);
  std::vector<std::vector<std::size_t>> cells_of(parts.count());
  for (std::size_t k = 0; k < open.size(); ++k)
    if (parts.id[k] >= 0) cells_of[parts.id[k]].push_back(k);
  for (std::vector<std::size_t>& cells : cells_of) {
    const double area = cells.size() * cell_area;
    if (area >= s.min_room_area) {
      seeds.from(cells, 0.0);
    } else if (area >= s.min_obstacle_area) {
      out.dropped.push_back({DroppedRegion::Why::TooSmall, std::move(cells)});
    } else {
      ++out.specks;
      out.speck_area += area;
    }
  }
  out.level = seeds.highest_split;
  out.seeds = seeds.count;
  std::vector<int>& label = seeds.label;
  const int next = seeds.count;
  grow(label, open, dist, w, h);

  // Seeds that met along an opening wider than a door are one room, and so are seeds that
  // met beside a free-standing obstacle: a doorway is a gap between two walls, and a level
  // high enough to part a room around its column would otherwise invent two doorways.
  // Repeat until no stretch between two rooms is either.
  const Islands isl = islands(open, w, h);
  std::vector<Contact> stretches;
  while (true) {
    stretches = contacts(label, dist, isl, w, h, r);
    const std::vector<std::set<int>> around = labels_around(isl, label, w, h);
    std::vector<double> peak(next + 1, 0.0);  // per room, its farthest cell from the obstacles
    for (std::size_t k = 0; k < label.size(); ++k)
      if (label[k] > 0) peak[label[k]] = std::max(peak[label[k]], dist[k]);
    std::vector<int> parent(next + 1);
    std::iota(parent.begin(), parent.end(), 0);
    bool joined = false;
    for (const Contact& c : stretches) {
      // Beside an obstacle only these two rooms surround: one room around a column.
      bool around_pair = false;
      for (int i : c.islands) {
        const std::set<int>& ls = around[i];
        around_pair = around_pair || std::all_of(ls.begin(), ls.end(), [&](int l) { return l == c.a || l == c.b; });
      }
      // Not narrower than the rooms on both sides: a cut across one room (a corridor parted
      // between two doorways), not a doorway.
      const bool neck = c.width + s.min_narrowing <= 2 * r * std::min(peak[c.a], peak[c.b]);
      if (c.width <= s.max_door_width && neck && !around_pair) continue;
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
    out.doorways.push_back({std::min(a, b), std::max(a, b), d->gx, d->gy, d->ux, d->uy, d->width});
  }
  std::sort(out.doorways.begin(), out.doorways.end(), [](const SegmentedDoorway& p, const SegmentedDoorway& q) {
    return std::tie(p.room1, p.room2, p.gy, p.gx) < std::tie(q.room1, q.room2, q.gy, q.gx);
  });
  return out;
}

}  // namespace snav::building
