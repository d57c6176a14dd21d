#include "snav/map/global_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::map {
namespace {

using test::doorway_yaml;
using test::rect_room_yaml;
using test::scene_yaml;

GlobalMap build(const std::string& yaml, MapSettings s = {}) {
  return GlobalMap::build(sgraph::parse_scene(yaml, "t.yaml").scene, s);
}

TEST(GlobalMap, TwoRoomsJoinedIntoOneFreeSpace) {
  const GlobalMap m = build(test::two_room_scene());
  EXPECT_EQ(m.rooms().size(), 2u);
  EXPECT_EQ(m.doorways().size(), 1u);
  EXPECT_EQ(m.free_space().size(), 1u);  // the passage joins them
  EXPECT_NEAR(m.free_area(), 12.0 + 11.4 + 0.9 * 0.2, 1e-6);
  EXPECT_NEAR(m.bounds().max_corner().x(), 8.0, 1e-12);
}

TEST(GlobalMap, RoomOfPointAtBoundaries) {
  const GlobalMap m = build(test::two_room_scene());
  EXPECT_EQ(m.room_at(Point(2, 1.5)), 1);
  EXPECT_EQ(m.room_at(Point(0, 0)), 1);      // corner belongs to the room
  EXPECT_EQ(m.room_at(Point(4.0, 0.5)), 1);  // on the wall face
  EXPECT_EQ(m.room_at(Point(4.2, 0.5)), 2);
  EXPECT_FALSE(m.room_at(Point(4.1, 0.5)));  // inside the wall
  EXPECT_FALSE(m.room_at(Point(-0.001, 1)));
  EXPECT_FALSE(m.room_at(Point(4.1, 1.5)));  // in the doorway, not a room
  EXPECT_EQ(m.doorway_at(Point(4.1, 1.5)), 100);
  EXPECT_TRUE(m.is_free(Point(4.1, 1.5)));
  EXPECT_FALSE(m.is_free(Point(4.1, 0.5)));
}

TEST(GlobalMap, ExactWallDistance) {
  const GlobalMap m = build(test::two_room_scene());
  EXPECT_NEAR(m.wall_distance(Point(1.0, 1.0)), 1.0, 1e-12);
  EXPECT_NEAR(m.wall_distance(Point(2.0, 1.5)), 1.5, 1e-12);
  EXPECT_NEAR(m.wall_distance(Point(4.1, 0.5)), -0.1,
              1e-12);  // in the wall, 0.1 m from either face
  EXPECT_NEAR(m.wall_distance(Point(4.1, 1.5)), 0.45, 1e-12);  // in the passage: its jambs
  EXPECT_NEAR(m.wall_distance(Point(-1.0, 1.5)), -1.0, 1e-12);
  EXPECT_TRUE(m.disc_fits(Point(4.1, 1.5), 0.2));
  EXPECT_FALSE(m.disc_fits(Point(4.1, 1.5), 0.5));
  EXPECT_FALSE(m.disc_fits(Point(3.9, 0.5), 0.2));
}

TEST(GlobalMap, SdfAgreesWithExactDistance) {
  const GlobalMap m = build(test::two_room_scene());
  for (double x = -0.3; x < 8.3; x += 0.137)
    for (double y = -0.3; y < 3.3; y += 0.119)
      EXPECT_NEAR(m.sdf().distance(x, y), m.wall_distance(Point(x, y)), m.settings().sdf_resolution)
          << x << ", " << y;
}

TEST(GlobalMap, ClosedDoorwayIsNotFreeSpace) {
  std::string yaml = test::two_room_scene();
  yaml.replace(yaml.find("width: 0.9"), 10, "width: 0.9, state: closed");
  const GlobalMap m = build(yaml);
  EXPECT_EQ(m.free_space().size(), 2u);
  EXPECT_FALSE(m.is_free(Point(4.1, 1.5)));
  EXPECT_FALSE(m.doorways()[0].open);
}

TEST(GlobalMap, CentimetreOverlapLoadsLargerOverlapIsRefused) {
  const auto door = std::vector<std::string>{};
  EXPECT_NO_THROW(
      build(scene_yaml({rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 3.97, 8, 0, 3)}, door)));
  try {
    build(scene_yaml({rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 3.5, 8, 0, 3)}, door));
    FAIL();
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps room 1"), std::string::npos) << e.what();
  }
}

TEST(GlobalMap, RefusesBadSettingsLoudly) {
  MapSettings s;
  s.sdf_resolution = 0;
  EXPECT_THROW(build(test::two_room_scene(), s), std::invalid_argument);
  s = {};
  s.overlap_tolerance = std::nan("");
  EXPECT_THROW(build(test::two_room_scene(), s), std::invalid_argument);
}

TEST(GlobalMap, CoarserSdfUsesLessMemory) {
  MapSettings coarse;
  coarse.sdf_resolution = 0.1;
  const GlobalMap a = build(test::two_room_scene());
  const GlobalMap b = build(test::two_room_scene(), coarse);
  EXPECT_GT(a.sdf().memory_bytes(), 3 * b.sdf().memory_bytes());
}

}  // namespace
}  // namespace snav::map
