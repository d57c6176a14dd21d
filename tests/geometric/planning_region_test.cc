#include "snav/geometric/planning_region.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace snav::geometric
