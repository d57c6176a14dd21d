#include "snav/sgraph/grid_building.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace snav::sgraph {
namespace {

// Jambs keep this much wall on each side of a doorway.
constexpr double kJamb = 0.1;

// The same numbers from every standard library: std::uniform_*_distribution and
// std::shuffle are implementation-defined, mt19937 itself is not.
double uniform01(std::mt19937& rng) { return rng() / 4294967296.0; }

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) { return parent[a] == a ? a : parent[a] = find(parent[a]); }
  bool join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

Plane plane(Id id, double nx, double ny, double at) {
  // n.p + d = 0 through `at` along the normal; S-Graphs writes d <= 0.
  Plane p{id, nx, ny, 0.0, 0.0 - at, {}};
  if (p.d > 0) p = {id, -nx, -ny, 0.0, -p.d, {}};
  return p;
}

}  // namespace

void GridBuildingSpec::validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("grid building: " + what);
  };
  if (rows < 1 || cols < 1 || rows > 200 || cols > 200 || rows * cols < 2)
    fail("rows and columns must be in [1, 200], with two rooms or more (rows " +
         std::to_string(rows) + ", columns " + std::to_string(cols) + ")");
  if (!(wall > 0 && wall <= 2)) fail("wall thickness must be in (0, 2] m");
  // The range a loaded scene's doorways must meet, so that every grid written loads again.
  if (!(door_width >= kMinDoorWidth && door_width <= kMaxDoorWidth)) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g] m", kMinDoorWidth, kMaxDoorWidth);
    fail(std::string("door width must be in ") + range);
  }
  const double need = door_width + 2 * kJamb;
  if (!(room_width >= need && room_depth >= need && room_width <= 1000 && room_depth <= 1000))
    fail("rooms must be at least the door width plus " + std::to_string(2 * kJamb) +
         " m of jambs (" + std::to_string(need) + " m) and at most 1000 m on each side");
  if (!(extra_doorways >= 0 && extra_doorways <= 1))
    fail("extra doorways must be a share in [0, 1]");
}

Scene make_grid_building(const GridBuildingSpec& g) {
  g.validate();
  Scene s;
  s.source = "grid " + std::to_string(g.rows) + "x" + std::to_string(g.cols) + " seed " +
             std::to_string(g.seed);
  s.default_door_width = g.door_width;
  s.wall_height = 2.5;
  const double pitch_x = g.room_width + g.wall, pitch_y = g.room_depth + g.wall;
  auto room_id = [&](int r, int c) { return Id(1 + r * g.cols + c); };
  Id next_plane = 1000000;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      Room room;
      room.id = room_id(r, c);
      room.name = "r" + std::to_string(r) + "c" + std::to_string(c);
      const double x0 = c * pitch_x, y0 = r * pitch_y;
      room.length = {g.room_width, g.room_depth};
      room.center = {x0 + 0.5 * g.room_width, y0 + 0.5 * g.room_depth};
      room.x_planes = {plane(next_plane, 1, 0, x0), plane(next_plane + 1, 1, 0, x0 + g.room_width)};
      room.y_planes = {plane(next_plane + 2, 0, 1, y0),
                       plane(next_plane + 3, 0, 1, y0 + g.room_depth)};
      next_plane += 4;
      s.rooms.push_back(room);
    }

  // Every wall between two neighbours, in a fixed order, then shuffled (Fisher-Yates).
  struct Wall {
    int r, c;
    bool east;  // between (r, c) and (r, c + 1); else (r, c) and (r + 1, c)
  };
  std::vector<Wall> walls;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      if (c + 1 < g.cols) walls.push_back({r, c, true});
      if (r + 1 < g.rows) walls.push_back({r, c, false});
    }
  std::mt19937 rng(g.seed);
  for (std::size_t k = walls.size(); k > 1; --k) std::swap(walls[k - 1], walls[rng() % k]);

  UnionFind rooms(g.rows * g.cols);
  Id next_door = 100000;
  for (const Wall& w : walls) {
    const int a = w.r * g.cols + w.c, b = w.east ? a + 1 : a + g.cols;
    // Kruskal over random weights: a random spanning tree; the rest by the extra share.
    const bool tree = rooms.join(a, b);
    const bool extra = uniform01(rng) < g.extra_doorways;
    const double u = uniform01(rng);
    if (!tree && !extra) continue;
    Doorway d;
    d.id = next_door++;
    d.room1_id = room_id(w.r, w.c);
    d.room2_id = w.east ? room_id(w.r, w.c + 1) : room_id(w.r + 1, w.c);
    const double along = w.east ? g.room_depth : g.room_width;
    const double lo = kJamb + 0.5 * g.door_width, hi = along - lo;
    const double offset = g.centred_doors ? 0.5 * along : lo + u * (hi - lo);
    const double x0 = w.c * pitch_x, y0 = w.r * pitch_y;
    d.pos = w.east ? Vec2{x0 + g.room_width + 0.5 * g.wall, y0 + offset}
                   : Vec2{x0 + offset, y0 + g.room_depth + 0.5 * g.wall};
    d.width = g.door_width;
    s.doorways.push_back(d);
    s.rooms[a].neighbour_ids.push_back(d.room2_id);
    s.rooms[b].neighbour_ids.push_back(d.room1_id);
  }
  std::sort(s.doorways.begin(), s.doorways.end(),
            [](const Doorway& x, const Doorway& y) { return x.id < y.id; });
  for (Room& r : s.rooms) std::sort(r.neighbour_ids.begin(), r.neighbour_ids.end());
  return s;
}

}  // namespace snav::sgraph
