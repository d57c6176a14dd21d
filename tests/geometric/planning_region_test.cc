#include "snav/geometric/planning_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::geometric {
namespace {

map::GlobalMap two_rooms() {
  return map::GlobalMap::build(sgraph::parse_scene(test::two_room_scene(), "t.yaml").scene);
}

TEST(PlanningRegion, ExactClearanceInRoomsAndPassage) {
  const map::GlobalMap m = two_rooms();
  const PlanningRegion r = PlanningRegion::from_map(m, {1, 2}, {100}, 0.5);
  EXPECT_EQ(r.piece_count(), 3u);
  EXPECT_NEAR(r.clearance(map::Point(1.0, 1.5)), 0.5, 1e-12);  // capped at max_radius
  EXPECT_NEAR(r.clearance(map::Point(0.2, 1.5)), 0.2, 1e-12);
  EXPECT_NEAR(r.clearance(map::Point(4.1, 1.5)), 0.45, 1e-12);  // passage centre: the jambs
  EXPECT_NEAR(r.clearance(map::Point(3.9, 1.5)), std::hypot(0.1, 0.45), 1e-9);  // the jamb corners
  EXPECT_NEAR(r.clearance(map::Point(3.9, 0.5)), 0.1, 1e-12);  // beside the opening: the wall
  EXPECT_LT(r.clearance(map::Point(4.1, 0.5)), 0);             // in the wall
  EXPECT_NEAR(r.area(), 12 + 11.4 + 0.9 * 0.24, 1e-9);
}

TEST(PlanningRegion, CentreStaysInTheRegionClearanceCountsTheRealWalls) {
  const map::GlobalMap m = two_rooms();
  // Room 1 alone: the centre may not enter the doorway, but the open doorway is no wall.
  const PlanningRegion open = PlanningRegion::from_map(m, {1}, {}, 0.5);
  EXPECT_FALSE(open.contains(map::Point(4.1, 1.5)));
  EXPECT_FALSE(open.contains(map::Point(5.0, 1.5)));
  EXPECT_NEAR(open.clearance(map::Point(3.9, 1.5)), std::hypot(0.1, 0.45), 1e-9);
  // With the doorway blocked, its opening is a wall.
  const PlanningRegion shut = PlanningRegion::from_map(m, {1}, {}, 0.5, {100});
  EXPECT_NEAR(shut.clearance(map::Point(3.9, 1.5)), 0.1, 1e-12);
  // A disc at the doorway's centre reaches into the next room: still valid.
  const PlanningRegion to_door = PlanningRegion::from_map(m, {1}, {100}, 0.5);
  EXPECT_NEAR(to_door.clearance(map::Point(4.1, 1.5)), 0.45, 1e-12);
}

TEST(PlanningRegion, SamplesStayInside) {
  const map::GlobalMap m = two_rooms();
  const PlanningRegion r = PlanningRegion::from_map(m, {2}, {100}, 0.5);
  ompl::RNG rng(7);
  int in_passage = 0;
  for (int k = 0; k < 20000; ++k) {
    const map::Point p = r.sample(rng);
    ASSERT_TRUE(r.contains(p));
    ASSERT_GE(p.x(), 4.0 - 0.02 - 1e-12);
    in_passage += p.x() < 4.2;
  }
  // Uniform over area: the passage holds about 0.9 * 0.22 of 11.6 m^2 (1.7%).
  EXPECT_NEAR(in_passage / 20000.0, 0.9 * 0.22 / (11.4 + 0.9 * 0.24), 0.005);
}

TEST(PlanningRegion, BoxClearanceIsDistanceToSides) {
  const PlanningRegion r = PlanningRegion::from_box(map::Box(map::Point(0, 0), map::Point(4, 2)));
  EXPECT_NEAR(r.clearance(map::Point(1, 1)), 1.0, 1e-12);
  EXPECT_NEAR(r.area(), 8.0, 1e-12);
}

// A room whose south wall is a sawtooth of `teeth` random teeth, and a plain room east of it
// behind a doorway: hundreds of walls and slivers, so every query goes through the grid.
map::GlobalMap sawtooth(int teeth, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> height(0.005, 0.4);
  std::ostringstream c;
  c.precision(17);
  c << "rooms:\n  - {id: 1, contour: [[0, 0]";
  for (int k = 0; k < teeth; ++k)
    c << ", [" << 8.0 * (k + 0.5) / teeth << ", " << height(gen) << "], [" << 8.0 * (k + 1) / teeth
      << ", 0]";
  c << ", [8, 6], [0, 6]]}\n  - {id: 2, contour: [[8.2, 0], [11, 0], [11, 6], [8.2, 6]]}\n"
    << "doorways:\n  - {id: 100, room1_id: 1, room2_id: 2, door_pos_w: {x: 8.1, y: 3, z: 0}, "
       "width: 0.9}\n";
  return map::GlobalMap::build(sgraph::parse_scene(c.str(), "saw.yaml").scene);
}

// The grid's answers against every wall read one by one, on rooms no grid was tuned on.
TEST(PlanningRegion, GridQueriesEqualAScanOfEveryWall) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const map::GlobalMap m = sawtooth(150 * seed, seed);
    const double radius = 0.5;
    const PlanningRegion r = PlanningRegion::from_map(m, {1}, {100}, radius);
    ASSERT_GT(r.piece_count(), 100u);
    // The walls around the region: rooms 1 and 2 and the passage.
    const map::MultiPolygon around =
        map::union_of({&m.room(1)->polygon, &m.room(2)->polygon, &m.doorway(100)->polygon});
    const std::vector<map::Segment> walls = map::boundary_segments(around);
    auto inside = [&](const map::Point& p) {
      return boost::geometry::covered_by(p, m.room(1)->polygon) ||
             boost::geometry::covered_by(p, m.doorway(100)->polygon);
    };
    auto wall_distance = [&](const map::Point& p) {
      double d = std::numeric_limits<double>::infinity();
      for (const map::Segment& s : walls) d = std::min(d, boost::geometry::distance(p, s));
      return d;
    };
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> x(-0.5, 9.0), y(-0.5, 6.5);
    int in = 0, clear = 0, blocked = 0;
    for (int k = 0; k < 3000; ++k) {
      const map::Point p(x(gen), y(gen));
      const double d = wall_distance(p);
      if (d < 1e-7) continue;  // on a wall: either answer is right
      ASSERT_EQ(r.contains(p), inside(p)) << p.x() << ", " << p.y();
      if (!inside(p)) continue;
      ++in;
      ASSERT_NEAR(r.clearance(p), std::min(d, radius), 1e-12) << p.x() << ", " << p.y();
      // A segment from p: clear when no wall comes within 0.3 m and its sampled points stay in.
      const map::Point q(p.x() + x(gen) / 4 - 1, p.y() + y(gen) / 4 - 0.75);
      const map::Segment pq(p, q);
      double near = std::numeric_limits<double>::infinity();
      for (const map::Segment& s : walls) near = std::min(near, boost::geometry::distance(pq, s));
      if (std::abs(near - 0.3) < 1e-9) continue;
      const double step = 0.05;
      const int n = std::max(1, static_cast<int>(std::ceil(boost::geometry::length(pq) / step)));
      bool stays = true;
      for (int j = 0; j <= n; ++j)
        stays = stays && r.contains(map::Point(p.x() + (q.x() - p.x()) * j / n,
                                               p.y() + (q.y() - p.y()) * j / n));
      const bool want = near > 0.3 && stays;
      ASSERT_EQ(r.segment_clear(p, q, 0.3, step), want) << p.x() << ", " << p.y();
      (want ? clear : blocked) += 1;
    }
    EXPECT_GT(in, 1000);
    EXPECT_GT(clear, 100);
    EXPECT_GT(blocked, 100);
  }
}

// Slivers of a sawtooth room are sampled by triangle, its other cells by rejection from their
// boxes: uniform over the room all the same.
TEST(PlanningRegion, SamplesOfAManyCorneredRoomAreUniform) {
  const map::GlobalMap m = sawtooth(400, 9);
  const PlanningRegion r = PlanningRegion::from_map(m, {1}, {}, 0.5);
  ompl::RNG rng(3);
  const int n = 40000;
  int west = 0, north = 0;
  for (int k = 0; k < n; ++k) {
    const map::Point p = r.sample(rng);
    ASSERT_TRUE(boost::geometry::covered_by(p, m.room(1)->polygon));
    west += p.x() < 4;
    north += p.y() > 3;
  }
  // Halves of the room by area: the teeth take a few per cent of the south half.
  const double area = r.area();
  EXPECT_NEAR(west / double(n), 0.5, 0.02);
  EXPECT_NEAR(north / double(n), 8.0 * 3 / area, 0.02);
}

// A room cut into a triangle (half its box) and a cell filling most of its box: samples stay
// uniform.
TEST(PlanningRegion, SamplesOfAnLShapedRoomAreUniform) {
  const map::GlobalMap m = map::GlobalMap::build(
      sgraph::parse_scene(
          "rooms:\n  - {id: 1, contour: [[0, 0], [6, 0], [1, 1], [1, 6], [0, 6]]}\n", "l.yaml")
          .scene);
  const PlanningRegion r = PlanningRegion::from_map(m, {1}, {}, 0.5);
  ASSERT_EQ(r.piece_count(), 2u);
  ompl::RNG rng(5);
  const int n = 40000;
  int low = 0;
  for (int k = 0; k < n; ++k) low += r.sample(rng).y() < 1;
  // The band y < 1 holds the triangle (3 m^2) and 0.5 m^2 of the other cell, of 8.5 m^2.
  EXPECT_NEAR(r.area(), 8.5, 1e-9);
  EXPECT_NEAR(low / double(n), 3.5 / 8.5, 0.01);
}

}  // namespace
}  // namespace snav::geometric
