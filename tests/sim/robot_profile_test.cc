#include "snav/sim/robot_profile.h"

#include <gtest/gtest.h>

#include "snav/sgraph/scene_error.h"
#include "test_support.h"

namespace snav::sim {
namespace {

TEST(RobotProfile, LivesBesideTheUrdf) {
  EXPECT_EQ(profile_path("/a/b/robot.urdf"), "/a/b/robot.profile.yaml");
  EXPECT_EQ(profile_path("/a/b/robot.xml"), "/a/b/robot.xml.profile.yaml");
}

TEST(RobotProfile, AbsentMeansNoLimits) {
  const RobotProfile p = load_robot_profile(test::source_dir() + "/models/diffbot.urdf");
  EXPECT_TRUE(p.source.empty());
  EXPECT_EQ(p.max_speed, 0);
}

TEST(RobotProfile, TheBurgersPublishedLimits) {
  const RobotProfile p =
      load_robot_profile(test::source_dir() + "/models/turtlebot3/turtlebot3_burger.urdf");
  EXPECT_DOUBLE_EQ(p.max_speed, 0.22);
  EXPECT_DOUBLE_EQ(p.max_turn_rate, 2.84);
  EXPECT_EQ(p.max_accel, 0);
}

std::string refusal(const std::string& text) {
  const std::string profile = test::write_temp("bot.profile.yaml", text);
  try {
    load_robot_profile(profile.substr(0, profile.size() - 13) + ".urdf");
  } catch (const sgraph::SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotProfile, MistakesAreRefusedWithTheFileAndTheFix) {
  const std::string typo = refusal("max_sped: 0.3\n");
  EXPECT_NE(typo.find("bot.profile.yaml"), std::string::npos) << typo;
  EXPECT_NE(typo.find("max_speed"), std::string::npos) << typo;  // did you mean
  EXPECT_NE(refusal("max_speed: -1\n").find("must be in"), std::string::npos);
  EXPECT_NE(refusal("max_speed: fast\n"), "");
  EXPECT_NE(refusal("- 1\n- 2\n"), "");
}

}  // namespace
}  // namespace snav::sim
