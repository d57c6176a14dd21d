#include "snav/building/room_segmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include "building/grid_components.h"
#include "snav/map/signed_distance_field.h"

namespace snav::building {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("segmentation setting " + what);
}

// Euclidean distance, in cells, from each open cell's centre to the nearest closed cell's
// centre; beyond the grid's edge counts as closed (a closed cell at each end of every line).
std::vector<double> distance_to_obstacles(const std::vector<char>& open, int w, int h) {
  std::vector<double> g(open.size());
  // Rows: the squared distance to the nearest closed cell of the row, by a sweep each way
  // (what the 1D transform gives on a binary row, in whole numbers).
  std::vector<int> left(w);
  for (int y = 0; y < h; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * w;
    for (int x = 0, last = -1; x < w; ++x) {
      if (!open[row + x]) last = x;
      left[x] = x - last;
    }
    for (int x = w - 1, next = w; x >= 0; --x) {
      if (!open[row + x]) next = x;
      const double d = std::min(left[x], next - x);
      g[row + x] = d * d;
    }
  }
  // Columns: the 1D transform along each, a block of columns at a time so that each row's
  // cells are read and written a cache line at a time.
  constexpr int kBlock = 8;
  std::vector<std::vector<double>> f(kBlock, std::vector<double>(h + 2, 0.0));
  std::vector<double> z, d;
  std::vector<int> v;
  for (int x0 = 0; x0 < w; x0 += kBlock) {
    const int n = std::min(kBlock, w - x0);
    for (int y = 0; y < h; ++y)
      for (int b = 0; b < n; ++b) f[b][y + 1] = g[static_cast<std::size_t>(y) * w + x0 + b];
    for (int b = 0; b < n; ++b) {
      map::distance_transform_1d(f[b], z, v, d);
      f[b].swap(d);
    }
    for (int y = 0; y < h; ++y)
      for (int b = 0; b < n; ++b) g[static_cast<std::size_t>(y) * w + x0 + b] = f[b][y + 1];
    for (int b = 0; b < n; ++b) f[b].front() = f[b].back() = 0.0;  // closed beyond the edges
  }
  for (double& x : g) x = std::sqrt(x);
  return g;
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
// The parts at every level are the nodes of one component tree of the distance transform,
// built once by union-find from the highest level down, so that climbing a part costs its
// children, not a rescan of its cells at every level (which made an open map cubic).
class SeedFinder {
 public:
  // A 4-connected part of the free space: a root of the tree.
  struct Part {
    int node = 0;
    std::int64_t cells = 0;
  };

  SeedFinder(const std::vector<double>& dist, const std::vector<char>& open, const OccupancyMap& m,
             const SegmentationSettings& s)
      : s_(s), r_(m.resolution) {
    const double step = s.level_step > 0 ? s.level_step : 0.5 * m.resolution;
    double top = 0;
    for (std::size_t k = 0; k < dist.size(); ++k)
      if (open[k]) top = std::max(top, dist[k] * r_);
    // The levels as the climb adds them up (u += step), from 0.
    level_.push_back(0.0);
    while (level_.back() < top) level_.push_back(level_.back() + step);
    build(dist, open, m.width, m.height, step);
  }

  // The free space's parts, in the order of their first cell (row-major).
  const std::vector<Part>& parts() const { return parts_; }

  // Seeds part `p` (from level 0).
  void seed(std::size_t p) { from(parts_[p].node, 0); }

  // Per cell: its seed 1..count, 0 none.
  std::vector<int> labels() const {
    // Parents are made after their children: from the last node down, each node takes its
    // own seed or its parent's.
    std::vector<int> seed_of(nodes_.size(), 0);
    for (std::size_t i = nodes_.size(); i-- > 0;) {
      const int up = nodes_[i].parent;
      seed_of[i] = seed_[i] > 0 ? seed_[i] : up >= 0 ? seed_of[up] : 0;
    }
    std::vector<int> out(node_of_.size(), 0);
    for (std::size_t k = 0; k < out.size(); ++k)
      if (node_of_[k] >= 0) out[k] = seed_of[node_of_[k]];
    return out;
  }

  // The cells of each part that `wanted` marks (per part), in row-major order.
  std::vector<std::vector<std::size_t>> cells_of(const std::vector<char>& wanted) const {
    std::vector<int> part_of(nodes_.size(), -1);
    for (std::size_t p = 0; p < parts_.size(); ++p) part_of[parts_[p].node] = static_cast<int>(p);
    for (std::size_t i = nodes_.size(); i-- > 0;)
      if (part_of[i] < 0) part_of[i] = part_of[nodes_[i].parent];
    std::vector<std::vector<std::size_t>> out(parts_.size());
    for (std::size_t k = 0; k < node_of_.size(); ++k) {
      if (node_of_[k] < 0) continue;
      const int p = part_of[node_of_[k]];
      if (wanted[p]) out[p].push_back(k);
    }
    return out;
  }

  int count = 0;
  double highest_split = 0;

 private:
  // The cells of a part above one level: the same from its parent's level + 1 up to `high`,
  // above which its children (which all start at high + 1) take over.
  struct Node {
    int high = 0;
    int parent = -1, first_child = -1, next_sibling = -1;
    std::int64_t cells = 0, sides = 0;  // sides: cell sides not shared with a cell of the part
    double top = 0;                     // its farthest cell from the obstacles, in cells
    std::size_t first_cell = 0;         // its lowest cell index, for a stable order
  };

  // A set of the union-find changed at the level being built: its node-to-be.
  struct Pending {
    std::int64_t cells = 0, sides = 0;
    double top = 0;
    std::size_t first_cell = 0;
    int root = 0;     // its root cell
    int merged = -1;  // the pending set it was merged into, if it was
  };

  // Per cell, its union-find parent and its root's tag, side by side: the cells of one level
  // lie all over the map, and each costs one cache line this way.
  struct Slot {
    int up = -1, tag = -1;
  };

  // The index of the highest level a cell at `d` metres lies above.
  int level_of(double d, double step) const {
    int i = static_cast<int>(std::min<double>(d / step, static_cast<double>(level_.size() - 1)));
    while (i > 0 && !(d > level_[i])) --i;
    while (i + 1 < static_cast<int>(level_.size()) && d > level_[i + 1]) ++i;
    return i;
  }

  void build(const std::vector<double>& dist, const std::vector<char>& open, int w, int h,
             double step) {
    const std::size_t n = dist.size();
    // The open cells by level, highest first (a counting sort), each with its squared
    // distance (a whole number of cells^2), so that reading the cells of a level reads their
    // distances in order too.
    std::vector<std::size_t> start(level_.size() + 1, 0);
    for (std::size_t k = 0; k < n; ++k)
      if (open[k]) ++start[level_of(dist[k] * r_, step) + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> order(start.back());
    {
      std::vector<std::size_t> at(start.begin(), start.end() - 1);
      for (std::size_t k = 0; k < n; ++k)
        if (open[k])
          order[at[level_of(dist[k] * r_, step)]++] = {
              static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(dist[k] * dist[k] + 0.5)};
    }
    // Union-find over the cells. A root's `tag` is its set's node (>= 0) or, for a set
    // changed at this level, -2 - its pending index; -1 for a cell not yet in.
    std::vector<Slot> slot(n);
    auto find = [&](int a) {
      while (slot[a].up != a) a = slot[a].up = slot[slot[a].up].up;
      return a;
    };
    node_of_.assign(n, -1);
    std::vector<Pending> pending;
    std::vector<int> roots;                 // of the pending sets
    std::vector<std::pair<int, int>> kids;  // (a cell of the set, the old node it took in)
    auto pend = [&](int root) -> Pending& {
      int& tag = slot[root].tag;
      if (tag <= -2) return pending[-2 - tag];
      const int old = tag;
      tag = -2 - static_cast<int>(pending.size());
      const Node& o = nodes_[old];
      pending.push_back({o.cells, o.sides, o.top, o.first_cell, root, -1});
      roots.push_back(root);
      kids.emplace_back(root, old);
      return pending.back();
    };
    for (int lv = static_cast<int>(level_.size()) - 1; lv >= 0; --lv) {
      pending.clear();
      roots.clear();
      kids.clear();
      for (std::size_t i = start[lv]; i < start[lv + 1]; ++i) {
        const std::size_t k = order[i].first;
        const int c = static_cast<int>(k);
        const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
        const std::size_t around[4] = {x > 0 ? k - 1 : n, x + 1 < w ? k + 1 : n, y > 0 ? k - w : n,
                                       y + 1 < h ? k + w : n};
        // The cell joins the set of its first neighbour already in (a set of its own when
        // none is), then every other neighbour's set is merged into that one.
        int into = -1;
        for (std::size_t nb : around)
          if (nb != n && slot[nb].up >= 0) {
            into = find(static_cast<int>(nb));
            break;
          }
        const double d = std::sqrt(static_cast<double>(order[i].second));
        // Until the level's nodes are made, a cell's node holds the pending set it joined.
        if (into < 0) {
          node_of_[k] = static_cast<int>(pending.size());
          slot[c] = {c, -2 - node_of_[k]};
          pending.push_back({1, 4, d, k, c, -1});
          roots.push_back(c);
          continue;
        }
        slot[c].up = into;
        Pending& joined = pend(into);
        node_of_[k] = -2 - slot[into].tag;
        joined.cells += 1;
        joined.sides += 4;
        joined.top = std::max(joined.top, d);
        joined.first_cell = std::min(joined.first_cell, k);
        for (std::size_t nb : around) {
          if (nb == n || slot[nb].up < 0 || nb == k) continue;
          int a = find(c), b = find(static_cast<int>(nb));
          pending[-2 - slot[a].tag].sides -= 2;  // the side c shares with nb, from both cells
          if (a == b) continue;
          pend(b);
          Pending* pa = &pending[-2 - slot[a].tag];
          Pending* pb = &pending[-2 - slot[b].tag];
          if (pa->cells < pb->cells) std::swap(a, b), std::swap(pa, pb);
          slot[b].up = a;
          pb->merged = -2 - slot[a].tag;
          pa->cells += pb->cells;
          pa->sides += pb->sides;
          pa->top = std::max(pa->top, pb->top);
          pa->first_cell = std::min(pa->first_cell, pb->first_cell);
        }
      }
      // Each set changed at this level becomes a node, the parent of the nodes it took in.
      for (int root : roots) {
        if (slot[root].up != root) continue;  // merged into another
        Pending& p = pending[-2 - slot[root].tag];
        Node node;
        node.high = lv;
        node.cells = p.cells;
        node.sides = p.sides;
        node.top = p.top;
        node.first_cell = p.first_cell;
        slot[root].tag = static_cast<int>(nodes_.size());
        p.merged = -2 - slot[root].tag;  // from now: the node it made, encoded
        nodes_.push_back(node);
      }
      // A pending set's node: the one made by the set it was (eventually) merged into.
      auto node_of_pending = [&](int i) {
        int j = i;
        while (pending[j].merged >= 0) j = pending[j].merged;
        const int node = -2 - pending[j].merged;
        while (pending[i].merged >= 0) {  // compress the chain
          const int next = pending[i].merged;
          pending[i].merged = -2 - node;
          i = next;
        }
        return node;
      };
      for (auto& [cell, old] : kids) cell = find(cell);
      std::sort(kids.begin(), kids.end(), [&](const auto& a, const auto& b) {
        return a.first != b.first ? a.first < b.first
                                  : nodes_[a.second].first_cell < nodes_[b.second].first_cell;
      });
      for (std::size_t i = kids.size(); i-- > 0;) {
        const int parent = slot[kids[i].first].tag;
        nodes_[kids[i].second].parent = parent;
        nodes_[kids[i].second].next_sibling = nodes_[parent].first_child;
        nodes_[parent].first_child = kids[i].second;
      }
      // The cells that joined at this level belong to their set's node at this level.
      for (std::size_t i = start[lv]; i < start[lv + 1]; ++i)
        node_of_[order[i].first] = node_of_pending(node_of_[order[i].first]);
    }
    for (std::size_t k = 0; k < n; ++k)
      if (open[k] && slot[k].up == static_cast<int>(k))
        parts_.push_back({slot[k].tag, nodes_[slot[k].tag].cells});
    std::sort(parts_.begin(), parts_.end(), [&](const Part& a, const Part& b) {
      return nodes_[a.node].first_cell < nodes_[b.node].first_cell;
    });
    seed_.assign(nodes_.size(), 0);
  }

  // Climbs from node `n`, a part at level index `at`.
  void from(int n, int at) {
    int search = n;
    std::vector<int> sized;
    for (int lv = at + 1; lv < static_cast<int>(level_.size()); ++lv) {
      const double u = level_[lv];
      sized.clear();
      if (lv <= nodes_[search].high) {
        if (room_sized(nodes_[search], u)) sized.push_back(search);
      } else {
        for (int c = nodes_[search].first_child; c >= 0; c = nodes_[c].next_sibling)
          if (room_sized(nodes_[c], u)) sized.push_back(c);
      }
      if (sized.size() >= 2) {
        highest_split = std::max(highest_split, u);
        for (int p : sized) from(p, lv);
        return;
      }
      if (sized.empty()) break;
      search = sized[0];
    }
    seed_[n] = ++count;
  }

  // Whether a part at level t stands for a room: its area widened by t (Steiner's formula,
  // area + perimeter t + pi t^2, the room it grows back into) reaches min_room_area, it is
  // more than a sliver (a twentieth of that) by itself, and it outlasts the level by half
  // of min_narrowing (its widest disc that much wider than the opening it was parted at):
  // the ridge of a corridor, about to vanish, breaks into bumps at its doorways.
  bool room_sized(const Node& part, double t) const {
    const double area = part.cells * r_ * r_;
    if (area < kCoreShare * s_.min_room_area) return false;
    if (part.top * r_ - t < std::max(0.5 * s_.min_narrowing, r_)) return false;
    return area + part.sides * r_ * t + M_PI * t * t >= s_.min_room_area;
  }

  static constexpr double kCoreShare = 0.05;
  const SegmentationSettings& s_;
  double r_ = 0;
  std::vector<double> level_;
  std::vector<int> node_of_, seed_;
  std::vector<Node> nodes_;
  std::vector<Part> parts_;
};

// The flood's queue: cells by squared distance to the obstacles (whole numbers of cells^2,
// in the order of the distances), the farthest first and, among equals, the first pushed:
// a bucket per squared distance, its cells linked in a list, and a bitmap of the non-empty
// buckets in levels of 64, to find the farthest in a few steps. Each cell enters once.
class FloodQueue {
 public:
  FloodQueue(std::size_t cells, std::uint64_t max_key)
      : next_(cells), head_(max_key + 1, kNone), tail_(max_key + 1, kNone) {
    std::size_t bits = max_key + 1;
    do {
      bits = (bits + 63) / 64;
      levels_.emplace_back(bits, 0);
    } while (bits > 1);
  }

  void push(std::uint32_t cell, std::uint64_t key) {
    next_[cell] = kNone;
    if (head_[key] == kNone) {
      head_[key] = cell;
      std::uint64_t i = key;
      for (std::vector<std::uint64_t>& level : levels_) {
        const std::uint64_t word = i / 64;
        const bool was = level[word] != 0;
        level[word] |= std::uint64_t{1} << (i % 64);
        if (was) break;
        i = word;
      }
    } else {
      next_[tail_[key]] = cell;
    }
    tail_[key] = cell;
  }

  bool pop(std::uint32_t& cell) {
    if (levels_.back()[0] == 0) return false;
    std::uint64_t key = 0;
    for (std::size_t l = levels_.size(); l-- > 0;)
      key = key * 64 + (63 - __builtin_clzll(levels_[l][key]));
    cell = head_[key];
    head_[key] = next_[cell];
    if (head_[key] == kNone) {
      std::uint64_t i = key;
      for (std::vector<std::uint64_t>& level : levels_) {
        const std::uint64_t word = i / 64;
        level[word] &= ~(std::uint64_t{1} << (i % 64));
        if (level[word] != 0) break;
        i = word;
      }
    }
    return true;
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> next_, head_, tail_;
  std::vector<std::vector<std::uint64_t>> levels_;  // bit i of level 0: bucket i is not empty
};

// Grows the labels over the open cells by flooding from the seeds downhill in the distance
// transform (a marker watershed: the cell farthest from the obstacles first, ties in the
// order reached), so that two rooms meet where the free space is narrowest between them, at
// a doorway's jambs, even when one seed sits at a higher level than the other. Steps go to
// the 8 neighbours, a diagonal one only between two open cells, so that no flood slips
// through a wall drawn as a diagonal staircase.
void grow(std::vector<int>& label, const std::vector<char>& open, const std::vector<double>& dist,
          int w, int h) {
  auto key = [&](std::size_t k) { return static_cast<std::uint64_t>(dist[k] * dist[k] + 0.5); };
  double farthest = 0;
  for (std::size_t k = 0; k < label.size(); ++k)
    if (open[k]) farthest = std::max(farthest, dist[k]);
  FloodQueue queue(label.size(), static_cast<std::uint64_t>(farthest * farthest + 0.5));
  // A queued cell holds its label-to-be, negated.
  auto push_neighbours = [&](std::size_t k, int l) {
    const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
        if (!open[n] || label[n] != 0) continue;
        if (dx != 0 && dy != 0 &&
            (!open[static_cast<std::size_t>(y) * w + nx] ||
             !open[static_cast<std::size_t>(ny) * w + x]))
          continue;
        label[n] = -l;
        queue.push(static_cast<std::uint32_t>(n), key(n));
      }
    }
  };
  for (std::size_t k = 0; k < label.size(); ++k)
    if (label[k] > 0) push_neighbours(k, label[k]);
  for (std::uint32_t k = 0; queue.pop(k);) {
    label[k] = -label[k];
    push_neighbours(k, label[k]);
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
std::vector<std::set<int>> labels_around(const Islands& isl, const std::vector<int>& label, int w,
                                         int h) {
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
        const double dx = static_cast<double>(k % w) + 0.5 - c.gx,
                     dy = static_cast<double>(k / w) + 0.5 - c.gy;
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
          "max_room_area must be finite and > min_room_area (got " + std::to_string(max_room_area) +
              ")");
  require(std::isfinite(min_door_width) && min_door_width > 0,
          "min_door_width must be > 0 m (got " + std::to_string(min_door_width) + ")");
  require(std::isfinite(max_door_width) && max_door_width > min_door_width,
          "max_door_width must be finite and > min_door_width (got " +
              std::to_string(max_door_width) + ")");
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
  std::vector<int> label;
  int next = 0;
  {
    SeedFinder seeds(dist, open, m, s);
    std::vector<char> small(seeds.parts().size(), 0);
    for (std::size_t p = 0; p < seeds.parts().size(); ++p) {
      const double area = seeds.parts()[p].cells * cell_area;
      if (area >= s.min_room_area) {
        seeds.seed(p);
      } else if (area >= s.min_obstacle_area) {
        small[p] = 1;
      } else {
        ++out.specks;
        out.speck_area += area;
      }
    }
    std::vector<std::vector<std::size_t>> cells = seeds.cells_of(small);
    for (std::size_t p = 0; p < cells.size(); ++p)
      if (small[p]) out.dropped.push_back({DroppedRegion::Why::TooSmall, std::move(cells[p])});
    out.level = seeds.highest_split;
    out.seeds = next = seeds.count;
    label = seeds.labels();
  }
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
        around_pair = around_pair || std::all_of(ls.begin(), ls.end(),
                                                 [&](int l) { return l == c.a || l == c.b; });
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
  std::sort(out.doorways.begin(), out.doorways.end(),
            [](const SegmentedDoorway& p, const SegmentedDoorway& q) {
              return std::tie(p.room1, p.room2, p.gy, p.gx) <
                     std::tie(q.room1, q.room2, q.gy, q.gx);
            });
  return out;
}

}  // namespace snav::building
