#include "snav/sim/urdf_importer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <vector>

#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sim/mjcf_builder.h"
#include "snav/sim/mujoco_world.h"
#include "test_support.h"

namespace snav::sim {
namespace {

// The diffbot with the first `from` replaced by `to`.
std::string diffbot_with(const std::string& from, const std::string& to) {
  std::string u = test::read_file(test::source_dir() + "/models/diffbot.urdf");
  const std::size_t at = u.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) u.replace(at, from.size(), to);
  return u;
}

// The diffbot with `xml` added at the end of the robot element.
std::string diffbot_plus(const std::string& xml) {
  return diffbot_with("</robot>", xml + "</robot>");
}

// The importer's refusal, "accepted", or what else it threw.
std::string message(const std::string& urdf) {
  try {
    import_urdf_text(urdf, "x.urdf");
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a refusal: ") + e.what();
  }
  return "accepted";
}

#define EXPECT_REFUSED(urdf, fragment)                     \
  do {                                                     \
    const std::string m_ = message(urdf);                  \
    EXPECT_NE(m_.find(fragment), std::string::npos) << m_; \
    EXPECT_EQ(m_.rfind("x.urdf: ", 0), 0u) << m_;          \
    EXPECT_NE(m_.find("(fix: "), std::string::npos) << m_; \
  } while (0)

TEST(UrdfImporter, Diffbot) {
  const RobotModel r = import_urdf(test::source_dir() + "/models/diffbot.urdf");
  EXPECT_EQ(r.name, "diffbot");
  EXPECT_EQ(r.bodies.front().link, "base_link");
  EXPECT_EQ(r.drive.left_joints.at(0), "wheel_left_joint");
  EXPECT_EQ(r.drive.right_joints.at(0), "wheel_right_joint");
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
  const RobotModel r = import_urdf(test::source_dir() + "/models/turtlebot3/turtlebot3_burger.urdf");
  EXPECT_EQ(r.drive.left_joints.at(0), "wheel_left_joint");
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
  const auto with = diffbot_with;
  const std::string base = R"(iyy="0.0321" iyz="0" izz="0.0492")";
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

TEST(UrdfImporter, RefusesAJointWhoseChildIsItsParent) {
  // Named to sort before scan_joint, so urdfdom keeps scan_joint as base_scan's parent joint
  // and lists base_scan among its own children: the walk from the root never ended.
  EXPECT_REFUSED(diffbot_plus(R"(<joint name="a_loop" type="fixed">
    <parent link="base_scan"/><child link="base_scan"/></joint>)"),
                 "joint a_loop: link base_scan is its own parent");
}

TEST(UrdfImporter, RefusesNamesWithControlCharacters) {
  // A link named with ESC reached the terminal raw, and one with U+0001 made the MJCF
  // ill-formed XML.
  EXPECT_REFUSED(diffbot_plus("<link name=\"evil\x1b[31m\"/>"),
                 "link evil\\x1b[31m: the name holds a control character (U+001B at offset 4)");
  EXPECT_REFUSED(diffbot_plus("<joint name=\"j&#1;\" type=\"fixed\"><parent link=\"base_link\"/>"
                              "<child link=\"extra\"/></joint><link name=\"extra\"/>"),
                 "holds a control character (U+0001");
}

TEST(UrdfImporter, RefusesALinkWithTwoParentJoints) {
  EXPECT_REFUSED(diffbot_plus(R"(<joint name="second_parent" type="fixed">
    <parent link="base_scan"/><child link="caster_link"/></joint>)"),
                 "link caster_link: is the child of two joints, caster_joint and second_parent");
  // A cycle below the root gives some link a second parent.
  EXPECT_REFUSED(diffbot_plus(R"(<joint name="back" type="fixed">
    <parent link="base_scan"/><child link="base_link"/></joint>
    <joint name="up" type="fixed"><parent link="base_scan"/>
      <child link="wheel_left_link"/></joint>)"),
                 "link wheel_left_link: is the child of two joints");
}

TEST(UrdfImporter, RefusesACycleOfJoints) {
  // Apart from the tree: urdfdom finds the root and the cycle was silently left out.
  const std::string cycle = R"(<link name="a"/><link name="b"/><link name="c"/>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
    <joint name="ca" type="fixed"><parent link="c"/><child link="a"/></joint>)";
  EXPECT_REFUSED(diffbot_plus(cycle), "form a cycle of links");
  const std::string m = message(diffbot_plus(cycle));
  EXPECT_NE(m.find("a -> b -> c -> a"), std::string::npos) << m;
  // Through the root, which then has a parent: urdfdom found no root and said only that.
  EXPECT_REFUSED(diffbot_plus(R"(<joint name="back" type="fixed">
    <parent link="wheel_left_link"/><child link="base_link"/></joint>)"),
                 "the joints wheel_left_joint, back form a cycle of links base_link -> "
                 "wheel_left_link -> base_link");
  // The cycle alone: the same.
  EXPECT_REFUSED("<robot name='r'>" + cycle + "</robot>", "form a cycle of links");
}

TEST(UrdfImporter, RefusesValuesUrdfdomCannotParse) {
  // urdfdom logged these and went on without the element: the base lost its mass or its
  // collision box, and the robot drove with a smaller footprint.
  EXPECT_REFUSED(diffbot_with(R"(<mass value="4.0"/>)", R"(<mass value="inf"/>)"),
                 "not a valid URDF: urdfdom: Inertial: mass [inf] is not a float");
  const std::string chassis_collision = R"(<collision>
      <origin xyz="-0.02 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.30 0.20 0.08"/></geometry>)";
  auto chassis = [&](const std::string& size) {
    std::string c = chassis_collision;
    c.replace(c.find("0.30 0.20 0.08"), 14, size);
    return diffbot_with(chassis_collision, c);
  };
  EXPECT_REFUSED(chassis("nan 0.2 0.08"), "Unable to parse component [nan]");
  EXPECT_REFUSED(chassis("nan 0.2 0.08"), "Could not parse collision element for Link [base_link]");
  EXPECT_REFUSED(chassis("0.3 0.2"), "Parser found 2 elements but 3 expected");
  EXPECT_REFUSED(diffbot_with(R"(xyz="0 0 0.14")", R"(xyz="0 0 1e999")"), "not a valid URDF");
}

TEST(UrdfImporter, UrdfdomErrorsAreCollectedPerThreadAndTheLogHandlerIsRestored) {
  const std::string good = test::read_file(test::source_dir() + "/models/diffbot.urdf");
  const std::string bad = diffbot_with(R"(<mass value="4.0"/>)", R"(<mass value="inf"/>)");
  std::vector<std::future<std::string>> runs;
  for (int k = 0; k < 8; ++k)
    runs.push_back(std::async(std::launch::async, [&, k] {
      std::string out;
      for (int i = 0; i < 20; ++i) out = message((k + i) % 2 ? bad : good);
      return out;
    }));
  for (int k = 0; k < 8; ++k) {
    const std::string m = runs[k].get();
    if ((k + 19) % 2)
      EXPECT_NE(m.find("mass [inf]"), std::string::npos) << m;
    else
      EXPECT_EQ(m, "accepted");
  }
  EXPECT_EQ(message(good), "accepted");
}

TEST(UrdfImporter, RefusesAWheelLimitOfZeroOrLess) {
  // The actuator took the scene's default torque instead, silently.
  const std::string limit = R"(<limit effort="1.5" velocity="20.0"/>)";
  EXPECT_REFUSED(diffbot_with(limit, R"(<limit effort="0" velocity="20.0"/>)"),
                 "joint wheel_left_joint: a driven wheel's effort limit is 0 N m; it must be > 0");
  EXPECT_REFUSED(diffbot_with(limit, R"(<limit effort="-3" velocity="20.0"/>)"),
                 "effort limit is -3 N m");
  EXPECT_REFUSED(diffbot_with(limit, R"(<limit effort="1.5" velocity="0"/>)"),
                 "a driven wheel's velocity limit is 0 rad/s");
}

// The robot in a small scene, compiled by MuJoCo.
void compile_scene_with(const RobotModel& robot) {
  static const map::GlobalMap m = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/tests/cli/bad_input/two_rooms.yaml").scene);
  install_mujoco_handlers();
  load_model_from_xml(build_mjcf(m, {}, RobotPlacement{&robot, 2.0, 2.0, 0.0}));
}

TEST(UrdfImporter, RefusesWhatMujocoCannotCompile) {
  // Each was accepted here and then failed MuJoCo's compiler with its raw text.
  const std::string wheel = R"(<cylinder radius="0.05" length="0.03"/>)";
  EXPECT_REFUSED(diffbot_with(wheel, R"(<cylinder radius="0.05" length="0"/>)"),
                 "link wheel_left_link: collision cylinder length = 0 m is not a plausible length");
  std::string no_wheels = test::read_file(test::source_dir() + "/models/diffbot.urdf");
  for (std::size_t p; (p = no_wheels.find(wheel)) != std::string::npos;)
    no_wheels.replace(p, wheel.size(), R"(<cylinder radius="0" length="0.03"/>)");
  EXPECT_REFUSED(no_wheels, "collision cylinder radius = 0 m");
  EXPECT_REFUSED(diffbot_with(R"(<mass value="4.0"/>)", R"(<mass value="1e30"/>)"),
                 "link base_link: inertial mass 1e+30 kg is implausible");
  EXPECT_REFUSED(
      diffbot_with(R"(<joint name="caster_joint" type="fixed">)",
                   R"(<joint name="caster_joint" type="continuous"><axis xyz="0 0 0"/>)"),
      "joint caster_joint: the axis has no direction");
  // Kilometres away: MuJoCo's inertia went singular at the first step.
  EXPECT_REFUSED(diffbot_with(R"(xyz="0 0 0.14")", R"(xyz="0 0 1e10")"),
                 "link base_scan: its frame lies 1e+10 m from the root link");
  EXPECT_REFUSED(diffbot_with(R"(<box size="0.30 0.20 0.08"/></geometry>
    </collision>)",
                              R"(<box size="0.30 0.20 1000"/></geometry>
    </collision>)"),
                 "collision box size z = 1000 m");
}

// The diffbot with `links` more links below its lidar: in a chain, or all on the lidar.
std::string more_links(int links, bool chained) {
  std::string c;
  std::string parent = "base_scan";
  for (int k = 0; k < links; ++k) {
    const std::string link = "chain_" + std::to_string(k);
    c += "<link name='" + link +
         "'><collision><geometry><sphere radius='0.01'/></geometry>"
         "</collision></link><joint name='j" +
         std::to_string(k) + "' type='fixed'><parent link='" + parent + "'/><child link='" + link +
         "'/></joint>\n";
    if (chained) parent = link;
  }
  return diffbot_plus(c);
}

TEST(UrdfImporter, RefusesMoreLinksThanMujocoCanNest) {
  // MuJoCo refused the scene: "XML_ELEMENT_DEPTH_EXCEEDED".
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_REFUSED(more_links(1000, true),
                 "robot diffbot: has 1005 links; at most 256 are supported");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  // base_scan is 2 deep: 62 more make 64.
  EXPECT_REFUSED(more_links(63, true),
                 "link chain_62: lies 65 links deep in the tree (the root is 1); at most 64");
  // The most there may be still compile.
  const RobotModel deep = import_urdf_text(more_links(62, true), "deep.urdf");
  EXPECT_NO_THROW(compile_scene_with(deep));
  const RobotModel wide = import_urdf_text(more_links(256 - 5, false), "wide.urdf");
  EXPECT_EQ(wide.bodies.size(), 256u);
  EXPECT_NO_THROW(compile_scene_with(wide));
}

TEST(UrdfImporter, RefusesXmlNestedTooDeep) {
  // urdfdom's TinyXML recursed once per level and overflowed the stack.
  const int n = 200000;
  std::string deep = "<robot name='r'>";
  for (int k = 0; k < n; ++k) deep += "<a>";
  for (int k = 0; k < n; ++k) deep += "</a>";
  EXPECT_REFUSED(deep + "</robot>",
                 "not a valid URDF: XML error on line 1: XML_ELEMENT_DEPTH_EXCEEDED");
}

TEST(UrdfImporter, TheBundledRobotsCompile) {
  EXPECT_NO_THROW(compile_scene_with(import_urdf(test::source_dir() + "/models/diffbot.urdf")));
  EXPECT_NO_THROW(compile_scene_with(import_urdf(test::source_dir() + "/models/turtlebot3/turtlebot3_burger.urdf")));
}

}  // namespace
}  // namespace snav::sim
