// The shortest path inside one room against an independent yardstick: the exact optimum
// (Polyanya on a mesh of the free space) of the room alone, for a disc of 1 mm. (At a radius
// of 1e-7 m the optimum's shrunk corners are arcs of points 1e-8 m apart, and it missed a
// way round a column's corner: a yardstick is only as good as the radii it is used at.)
#include "semantic/room_geodesic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "snav/geometric/exact_optimum.h"

namespace snav::semantic {
namespace {

namespace bg = boost::geometry;

// An L of 12 x 10 m with a jagged south wall (as a traced map draws it) and two columns.
map::RoomContour jagged_room() {
  map::RoomContour c;
  c.id = 1;
  std::vector<map::Point> outer;
  for (int k = 0; k <= 24; ++k) outer.emplace_back(0.5 * k, (k % 2) ? 0.06 : 0.0);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{12, 4}, {5, 4}, {5, 10}, {0, 10}})
    outer.emplace_back(x, y);
  for (const map::Point& p : outer) c.polygon.outer().push_back(p);
  c.polygon.outer().push_back(outer.front());
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{2, 2}, {7, 1.5}}) {
    c.polygon.inners().emplace_back();
    auto& h = c.polygon.inners().back();
    for (const auto& [u, v] : std::vector<std::pair<double, double>>{{0, 0}, {0.6, 0}, {0.6, 0.8}, {0, 0.8}, {0, 0}})
      h.emplace_back(x + u, y + v);
  }
  bg::correct(c.polygon);
  c.convex = false;
  return c;
}

TEST(RoomGeodesic, EqualsTheExactOptimumInsideAJaggedLWithColumns) {
  const map::RoomContour room = jagged_room();
  ASSERT_TRUE(bg::is_valid(room.polygon));
  const RoomGeodesic g(room);
  constexpr double kRadius = 1e-3;
  const geometric::ExactOptimum opt(map::MultiPolygon{room.polygon}, kRadius);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0, 12), y(0, 10);
  int checked = 0;
  while (checked < 300) {
    // Drawn in sequence: the order of a call's arguments is the compiler's choice.
    const double ax = x(rng), ay = y(rng), bx = x(rng), by = y(rng);
    const map::Point a(ax, ay), b(bx, by);
    if (!bg::within(a, room.polygon) || !bg::within(b, room.polygon)) continue;
    std::vector<map::Point> path;
    const auto best = opt.shortest(a, b, &path);
    if (!best) continue;  // a point within 1 mm of a wall
    // A point path is never longer than a disc's; the disc's detour round each corner it
    // turns at is about a millimetre: 2 mm allowed (the defect above was 48 mm).
    const double d = g.distance(a, b);
    EXPECT_LE(d, *best + 1e-9);
    EXPECT_NEAR(d, *best, 2e-3) << "(" << a.x() << ", " << a.y() << ") -> (" << b.x()
                                              << ", " << b.y() << ")" << [&] {
                                                   std::string s;
                                                   for (const map::Point& p : path)
                                                     s += " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
                                                   return s;
                                                 }();
    ++checked;
  }
}

TEST(RoomGeodesic, APointOutsideIsTakenToTheRoomFirst) {
  const RoomGeodesic g(jagged_room());
  // 0.1 m beyond the west wall, then straight on inside.
  EXPECT_NEAR(g.distance(map::Point(-0.1, 8), map::Point(2, 8)), 2.1, 1e-9);
}

}  // namespace
}  // namespace snav::semantic
