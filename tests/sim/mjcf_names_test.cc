// The MJCF naming contract: the names mjcf_names.h spells are the ones the scene has, and
// the scene has no others.
#include "snav/sim/mjcf_names.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/sim_test_scenes.h"
#include "snav/sim/mjcf_builder.h"
#include "snav/sim/mujoco_world.h"

namespace snav::sim {
namespace {

TEST(MjcfNames, SpellTheNames) {
  EXPECT_EQ(mjcf::wall_geom(3), "wall_3");
  EXPECT_EQ(mjcf::door(106), "door_106");
  EXPECT_EQ(mjcf::room_geom(1, "kitchen"), "room_1_kitchen");
  EXPECT_EQ(mjcf::room_geom(4, ""), "room_4");
  EXPECT_EQ(mjcf::tile_body(0, -1), "tile_0_-1");
  EXPECT_EQ(mjcf::robot("base_link"), "robot_base_link");
  EXPECT_EQ(mjcf::wheel_actuator(mjcf::kLeft, 0), "wheel_left");
  EXPECT_EQ(mjcf::wheel_actuator(mjcf::kRight, 1), "wheel_right_2");
  EXPECT_TRUE(mjcf::is_obstacle("wall_0"));
  EXPECT_TRUE(mjcf::is_obstacle("door_100"));
  EXPECT_FALSE(mjcf::is_obstacle("robot_base_link_col0"));
  EXPECT_FALSE(mjcf::is_obstacle("floor"));
  EXPECT_FALSE(mjcf::is_obstacle(nullptr));
}

TEST(MjcfNames, EveryNameIsInTheSceneAndTheSceneHasNoOthers) {
  const map::GlobalMap& m = test_scenes::paper();
  const RobotModel husky = test_scenes::robot("husky_like.urdf");  // two wheels a side
  ModelPtr model = load_model_from_xml(build_mjcf(m, {}, RobotPlacement{&husky, 3, 3, 0}));
  const mjModel* mm = model.get();
  auto has = [&](mjtObj type, const std::string& name) {
    return mj_name2id(mm, type, name.c_str()) >= 0;
  };
  EXPECT_EQ(std::string(mm->names), mjcf::kModel);  // the model's name comes first
  EXPECT_TRUE(has(mjOBJ_BODY, mjcf::kWorldBody));
  EXPECT_TRUE(has(mjOBJ_GEOM, mjcf::kFloor));
  EXPECT_TRUE(has(mjOBJ_LIGHT, mjcf::kSun));
  EXPECT_TRUE(has(mjOBJ_TEXTURE, mjcf::kGridTexture));
  for (const char* mat : {mjcf::kFloorMaterial, mjcf::kWallMaterial, mjcf::kDoorMaterial,
                          mjcf::kRoomMaterial, mjcf::kRobotMaterial, mjcf::kWheelMaterial})
    EXPECT_TRUE(has(mjOBJ_MATERIAL, mat)) << mat;
  EXPECT_TRUE(has(mjOBJ_JOINT, mjcf::kRobotRoot));
  EXPECT_TRUE(has(mjOBJ_BODY, mjcf::robot(husky.bodies.front().link)));
  EXPECT_TRUE(has(mjOBJ_BODY, mjcf::robot(husky.scan_link)));
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_TRUE(has(mjOBJ_ACTUATOR, mjcf::wheel_actuator(mjcf::kLeft, k))) << k;
    EXPECT_TRUE(has(mjOBJ_ACTUATOR, mjcf::wheel_actuator(mjcf::kRight, k))) << k;
  }
  for (const map::DoorwayPassage& d : m.doorways()) {
    EXPECT_TRUE(has(mjOBJ_BODY, mjcf::door(d.id))) << d.id;
    EXPECT_TRUE(has(mjOBJ_GEOM, mjcf::door(d.id))) << d.id;
  }
  for (const map::RoomContour& r : m.rooms())
    EXPECT_TRUE(has(mjOBJ_GEOM, mjcf::room_geom(r.id, r.name))) << r.id;
  EXPECT_TRUE(has(mjOBJ_GEOM, mjcf::wall_geom(0)));
  EXPECT_TRUE(has(mjOBJ_BODY, mjcf::tile_body(0, 0)));
  // No name outside the contract.
  for (int g = 0; g < mm->ngeom; ++g) {
    const char* n = mj_id2name(mm, mjOBJ_GEOM, g);
    ASSERT_NE(n, nullptr) << "geom " << g << " has no name";
    EXPECT_TRUE(std::string(n) == mjcf::kFloor || mjcf::has_prefix(n, mjcf::kRoomPrefix) ||
                mjcf::is_obstacle(n) || mjcf::has_prefix(n, mjcf::kRobotPrefix))
        << n;
  }
  for (int b = 1; b < mm->nbody; ++b) {
    const char* n = mj_id2name(mm, mjOBJ_BODY, b);
    ASSERT_NE(n, nullptr) << "body " << b << " has no name";
    EXPECT_TRUE(mjcf::has_prefix(n, mjcf::kTilePrefix) || mjcf::has_prefix(n, mjcf::kDoorPrefix) ||
                mjcf::has_prefix(n, mjcf::kRobotPrefix))
        << n;
  }
  for (int a = 0; a < mm->nu; ++a)
    EXPECT_TRUE(mjcf::has_prefix(mj_id2name(mm, mjOBJ_ACTUATOR, a), mjcf::kWheelPrefix)) << a;
}

}  // namespace
}  // namespace snav::sim
