#include "snav/map/doorway_passage.h"

#include <gtest/gtest.h>

#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::map {
namespace {

struct TwoRooms {
  RoomContour a, b;
  sgraph::Doorway door;
  TwoRooms() {
    const sgraph::Scene s = sgraph::parse_scene(test::two_room_scene(), "two.yaml").scene;
    a = build_room_contour(s.rooms[0]);
    b = build_room_contour(s.rooms[1]);
    door = s.doorways[0];
  }
};

TEST(DoorwayPassage, BridgesTheWallGapCentredOnTheDoor) {
  TwoRooms t;
  const DoorwayPassage p = build_doorway_passage(t.door, t.a, t.b, {});
  EXPECT_NEAR(p.mouth1.x(), 4.0, 1e-12);
  EXPECT_NEAR(p.mouth1.y(), 1.5, 1e-12);
  EXPECT_NEAR(p.mouth2.x(), 4.2, 1e-12);
  EXPECT_NEAR(p.depth, 0.2, 1e-12);
  Box box;
  bg::envelope(p.polygon, box);
  EXPECT_NEAR(box.min_corner().y(), 1.05, 1e-12);
  EXPECT_NEAR(box.max_corner().y(), 1.95, 1e-12);
  EXPECT_NEAR(box.min_corner().x(), 4.0 - 0.02, 1e-12);  // overlaps each room a little
  EXPECT_NEAR(box.max_corner().x(), 4.2 + 0.02, 1e-12);
  EXPECT_NEAR(bg::area(p.polygon), 0.9 * 0.24, 1e-9);
}

TEST(DoorwayPassage, SnapsAnOffCentreDoorOntoTheWalls) {
  TwoRooms t;
  t.door.pos = {4.05, 2.0};  // nearer room 1's wall, still in the gap
  const DoorwayPassage p = build_doorway_passage(t.door, t.a, t.b, {});
  EXPECT_NEAR(p.mouth1.x(), 4.0, 1e-12);
  EXPECT_NEAR(p.mouth2.x(), 4.2, 1e-12);
  EXPECT_NEAR(p.mouth1.y(), 2.0, 1e-12);
}

TEST(DoorwayPassage, RefusesADoorNowhereNearTheWalls) {
  TwoRooms t;
  t.door.pos = {2.0, 1.5};  // the middle of room 1
  try {
    build_doorway_passage(t.door, t.a, t.b, {});
    FAIL();
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere near"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("doorway 100"), std::string::npos) << e.what();
  }
}

TEST(DoorwayPassage, RefusesAnOpeningWiderThanItsWall) {
  TwoRooms t;
  t.door.width = 3.5;
  EXPECT_THROW(build_doorway_passage(t.door, t.a, t.b, {}), sgraph::SceneError);
}

}  // namespace
}  // namespace snav::map
