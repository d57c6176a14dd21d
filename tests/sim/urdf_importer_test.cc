#include "sim/urdf_importer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"

namespace snav::sim {
namespace {

TEST(UrdfImporter, Diffbot) {
  const RobotModel r = import_urdf(test::source_dir() + "/models/diffbot.urdf");
  EXPECT_EQ(r.name, "diffbot");
  EXPECT_EQ(r.bodies.front().link, "base_link");
  EXPECT_EQ(r.drive.left_joint, "wheel_left_joint");
  EXPECT_EQ(r.drive.right_joint, "wheel_right_joint");
  EXPECT_NEAR(r.drive.wheel_radius, 0.05, 1e-12);
  EXPECT_NEAR(r.drive.separation, 0.26, 1e-9);
  EXPECT_NEAR(r.drive.max_torque, 1.5, 1e-12);
  EXPECT_NEAR(r.drive.max_wheel_speed, 20.0, 1e-12);
  EXPECT_NEAR(r.footprint_radius, 0.20, 0.01);
  EXPECT_TRUE(r.warnings.empty());
  int wheels = 0;
  for (const auto& b : r.bodies)
    for (const auto& g : b.geoms) wheels += g.wheel;
  EXPECT_EQ(wheels, 2);
}

TEST(UrdfImporter, TurtleBot3FixtureFallsBackToCollisionGeometry) {
  const std::string shared = test::shared_dir();
  if (shared.empty()) GTEST_SKIP() << "../shared is absent";
  const RobotModel r = import_urdf(shared + "/fixtures/turtlebot3_burger.urdf");
  EXPECT_EQ(r.drive.left_joint, "wheel_left_joint");
  EXPECT_NEAR(r.drive.wheel_radius, 0.033, 1e-9);
  EXPECT_NEAR(r.drive.separation, 0.160, 1e-9);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("collision geometry"), std::string::npos);
}

std::string one_wheel() {
  return R"(<robot name="unicycle">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <joint name="w" type="continuous"><parent link="base"/><child link="wheel"/>
    <origin xyz="0 0.1 0.05" rpy="-1.5707963 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="wheel"><collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision></link>
</robot>)";
}

TEST(UrdfImporter, RefusesARobotThatIsNotADiffDrive) {
  try {
    import_urdf_text(one_wheel(), "unicycle.urdf");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unicycle.urdf"), std::string::npos) << m;
    EXPECT_NE(m.find("not a differential drive"), std::string::npos) << m;
    EXPECT_NE(m.find("found 1"), std::string::npos) << m;
  }
}

TEST(UrdfImporter, RefusesAnInertiaNoBodyHas) {
  // Found by fuzzing: MuJoCo refused these at compile time, after the importer had accepted.
  const std::string good = test::read_file(test::source_dir() + "/models/diffbot.urdf");
  auto with = [&good](const std::string& from, const std::string& to) {
    std::string u = good;
    u.replace(u.find(from), from.size(), to);
    return u;
  };
  const std::string base = R"(iyy="0.0321" iyz="0" izz="0.0492")";
  auto message = [](const std::string& urdf) {
    try {
      import_urdf_text(urdf, "x.urdf");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(good), "accepted");
  EXPECT_NE(message(with(base, R"(iyy="0.0321" iyz="0" izz="0.1")")).find("triangle inequality"),
            std::string::npos);
  EXPECT_NE(message(with(base, R"(iyy="-0.0321" iyz="0" izz="0.0492")")).find("negative principal"),
            std::string::npos);
  EXPECT_NE(message(with(R"(ixx="0.0214" ixy="0" ixz="0" iyy="0.0321" iyz="0" izz="0.0492")",
                         R"(ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0")"))
                .find("zero principal moment"),
            std::string::npos);
}

TEST(UrdfImporter, RefusesBrokenXml) {
  EXPECT_THROW(import_urdf_text("<robot name='x'><link name='a'>", "broken.urdf"),
               std::invalid_argument);
  EXPECT_THROW(import_urdf("/nonexistent.urdf"), std::invalid_argument);
}

TEST(UrdfImporter, MeshOnlyCollisionIsSkippedWithAWarningAndRefusedWithoutWheels) {
  const std::string mesh_only = R"(<robot name="m"><link name="base"><collision><geometry>
    <mesh filename="package://x/base.stl"/></geometry></collision></link></robot>)";
  EXPECT_THROW(import_urdf_text(mesh_only, "mesh.urdf"), std::invalid_argument);
}

}  // namespace
}  // namespace snav::sim
