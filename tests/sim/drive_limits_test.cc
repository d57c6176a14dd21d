#include "snav/sim/drive_limits.h"

#include <gtest/gtest.h>

#include "snav/sim/mjcf_builder.h"
#include "sim/sim_test_scenes.h"

namespace snav::sim {
namespace {

const auto model = test_scenes::robot;

TEST(DriveLimits, TractionTorqueIsWhereAWheelStartsToSpin) {
  RobotModel r;
  r.bodies.resize(2);
  r.bodies[0].mass = 3.0;
  r.bodies[1].mass = 1.0;
  r.drive.left_joints = {"l"};
  r.drive.right_joints = {"r"};
  r.drive.wheel_radius = 0.05;
  EXPECT_DOUBLE_EQ(total_mass(r), 4.0);
  EXPECT_NEAR(traction_torque(r, 1.0), 1.0 * 4.0 * 9.81 * 0.05 / 2, 1e-12);
  r.drive.left_joints.push_back("l2");  // a skid steer shares the weight over more wheels
  r.drive.right_joints.push_back("r2");
  EXPECT_NEAR(traction_torque(r, 1.0), 1.0 * 4.0 * 9.81 * 0.05 / 4, 1e-12);
}

TEST(DriveLimits, TheUrdfsLimitsComeFirstThenTheRobotsMass) {
  const RobotModel diffbot = model("diffbot.urdf");  // effort 1.5, velocity 20
  const DriveLimits d = drive_limits(diffbot, SceneSettings{});
  EXPECT_DOUBLE_EQ(d.wheel_torque, 1.5);
  EXPECT_DOUBLE_EQ(d.wheel_speed, 20.0);
  EXPECT_NEAR(d.wheel_gain, 1.5 * diffbot.drive.wheel_radius / 0.05, 1e-12);
  EXPECT_NEAR(d.top_speed, 20.0 * diffbot.drive.wheel_radius, 1e-12);
  const RobotModel tb3 = model("turtlebot3/turtlebot3_burger.urdf");  // no limits at all
  const DriveLimits t = drive_limits(tb3, SceneSettings{});
  EXPECT_NEAR(t.wheel_torque, traction_torque(tb3, SceneSettings{}.wheel_friction), 1e-12);
  EXPECT_LT(t.wheel_torque, 0.3);  // a 1 kg robot: not the 1.5 N m of a constant
  EXPECT_DOUBLE_EQ(t.wheel_speed, SceneSettings::kDefaultWheelSpeed);
  SceneSettings given;  // the scene's own values replace the derived ones
  given.wheel_torque = 0.7;
  given.wheel_kv = 3.0;
  EXPECT_DOUBLE_EQ(drive_limits(tb3, given).wheel_torque, 0.7);
  EXPECT_DOUBLE_EQ(drive_limits(tb3, given).wheel_gain, 3.0);
}

TEST(FitTracker, TakesTheRobotsTopSpeedAtMostTheDefault) {
  const RobotModel diffbot = model("diffbot.urdf");
  const TrackerSettings t = fit_tracker(diffbot, drive_limits(diffbot, {}), TrackerSettings{});
  EXPECT_DOUBLE_EQ(t.max_speed, TrackerSettings::kDefaultMaxSpeed);
  // The Burger's URDF has no limits; its profile beside it gives the published ones.
  const RobotModel tb3 = model("turtlebot3/turtlebot3_burger.urdf");
  ASSERT_FALSE(tb3.profile.source.empty());
  const TrackerSettings b = fit_tracker(tb3, drive_limits(tb3, {}), TrackerSettings{});
  EXPECT_DOUBLE_EQ(b.max_speed, 0.22);
  EXPECT_LE(b.max_turn_rate, 2.84);
}

TEST(FitTracker, ASpeedAboveTheRobotsIsRefusedNotLowered) {
  const RobotModel tb3 = model("turtlebot3/turtlebot3_burger.urdf");
  TrackerSettings wanted;
  wanted.max_speed = 0.5;
  try {
    fit_tracker(tb3, drive_limits(tb3, {}), wanted);
    FAIL() << "accepted 0.5 m/s for a 0.22 m/s robot";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("turtlebot3_burger"), std::string::npos) << m;
    EXPECT_NE(m.find("0.22"), std::string::npos) << m;
    EXPECT_NE(m.find("profile"), std::string::npos) << m;
  }
  wanted.max_speed = 0.2;  // within: kept as asked
  EXPECT_DOUBLE_EQ(fit_tracker(tb3, drive_limits(tb3, {}), wanted).max_speed, 0.2);
}

TEST(FitTracker, ASkidSteerTurnsSlowerThanItsWheelsAlone) {
  const RobotModel husky = model("husky_like.urdf");
  ASSERT_EQ(husky.drive.left_joints.size(), 2u);
  const DriveLimits l = drive_limits(husky, {});
  const TrackerSettings t = fit_tracker(husky, l, TrackerSettings{});
  EXPECT_NEAR(t.max_turn_rate, 0.9 * 0.5 * l.top_turn_rate, 1e-9);
  EXPECT_GT(husky.drive.turning_separation, husky.drive.separation);
}

}  // namespace
}  // namespace snav::sim
