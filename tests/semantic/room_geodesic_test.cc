// The shortest path inside one room against an independent yardstick: the exact optimum
// (Polyanya on a mesh of the free space) of the room alone, for a disc of zero radius.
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
  const geometric::ExactOptimum opt(map::MultiPolygon{room.polygon}, 1e-7);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0, 12), y(0, 10);
  int checked = 0;
  while (checked < 300) {
    const map::Point a(x(rng), y(rng)), b(x(rng), y(rng));
    if (!bg::within(a, room.polygon) || !bg::within(b, room.polygon)) continue;
    const auto best = opt.shortest(a, b);
    if (!best) continue;  // a point within 1e-7 m of a wall
    EXPECT_NEAR(g.distance(a, b), *best, 1e-4) << "(" << a.x() << ", " << a.y() << ") -> (" << b.x()
                                              << ", " << b.y() << ")";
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
