// Robots of other builds than the diffbot the harness was first tuned on, in MuJoCo: a
// caster rover, a TurtleBot3 Burger (its real URDF), skid steers. The figures the issue
// tracker's users check: measured speed against commanded, wheel slip, a diagnosis when a
// robot cannot follow its commands, and a tracker that keeps within the planning margin.
#include <gtest/gtest.h>

#include <cmath>

#include "snav/sim/rollout.h"
#include "sim/sim_test_scenes.h"
#include "snav/sim/tracking_bound.h"

namespace snav::sim {
namespace {

using test_scenes::paper;
using test_scenes::robot;

const std::vector<map::Point> kAcrossTheKitchen = {map::Point(1.0, 3.0), map::Point(5.0, 3.0)};

TEST(RealRobots, ACasterRoverDrivesAtItsCommandedSpeed) {
  // Two driven wheels and casters front and rear: its casters dragged at the floor's
  // friction once (6 m in 120 s at a commanded 0.5 m/s).
  const RunResult r = drive_path(paper(), robot("caster_rover.urdf"), kAcrossTheKitchen, {});
  ASSERT_EQ(r.status, RunStatus::Success) << r.message;
  EXPECT_GT(r.motion.straight_time, 3.0);
  EXPECT_NEAR(r.motion.commanded_speed, TrackerSettings::kDefaultMaxSpeed, 0.01);
  EXPECT_NEAR(r.motion.speed_ratio(), 1.0, 0.1);
  EXPECT_LT(r.motion.wheel_slip(), 0.05);
  EXPECT_LT(r.time_to_goal, 4.0 / TrackerSettings::kDefaultMaxSpeed + 4.0);
}

TEST(RealRobots, TheTurtleBot3KeepsItsPublishedTopSpeedAndStaysLevel) {
  const RobotModel tb3 = robot("turtlebot3/turtlebot3_burger.urdf");
  const RunResult r = drive_path(paper(), tb3, kAcrossTheKitchen, {});
  ASSERT_EQ(r.status, RunStatus::Success) << r.message;
  EXPECT_NEAR(r.motion.commanded_speed, 0.22, 0.01);  // its profile, not 0.5 m/s
  EXPECT_NEAR(r.motion.speed_ratio(), 1.0, 0.1);
  EXPECT_NEAR(r.driven_length, 4.0, 0.15);
  EXPECT_LT(r.xte_max, 0.02);
}

TEST(RealRobots, AMasslessRootLinkWeighsNothingWhereverTheRobotStands) {
  // The Burger's base_footprint has no inertial. Left to MuJoCo's boundmass its gram sat at
  // the robot's world position: placed at (12.9, 6.9) the robot tipped onto its nose.
  const RobotModel tb3 = robot("turtlebot3/turtlebot3_burger.urdf");
  for (const auto& [x, y] : {std::pair{1.0, 3.0}, std::pair{12.88, 6.9}}) {
    const RunResult r =
        drive_path(paper(), tb3, {map::Point(x, y), map::Point(x + 1.5, y)}, RunSettings{});
    EXPECT_EQ(r.status, RunStatus::Success) << x << "," << y << ": " << r.message;
    EXPECT_LT(r.max_sink, 0.005) << x << "," << y;
    EXPECT_EQ(r.contacts, 0);
  }
}

TEST(RealRobots, SkidSteerBasesImportAndTurnAsCommanded) {
  for (const char* file : {"jackal_like.urdf", "husky_like.urdf"}) {
    const RobotModel bot = robot(file);
    EXPECT_EQ(bot.drive.left_joints.size(), 2u) << file;
    EXPECT_GT(bot.drive.wheelbase, 0) << file;
    // An L through the kitchen: a 90 degree turn that only a turning skid steer makes.
    const RunResult r = drive_path(
        paper(), bot, {map::Point(1.5, 1.5), map::Point(4.0, 1.5), map::Point(4.0, 4.5)}, {});
    ASSERT_EQ(r.status, RunStatus::Success) << file << ": " << r.message;
    EXPECT_EQ(r.contacts, 0) << file;
    EXPECT_LT(r.xte_max, kDefaultMargin) << file;
    EXPECT_NEAR(r.motion.speed_ratio(), 1.0, 0.1) << file;
  }
}

TEST(RealRobots, MotorsTooWeakEndStalledNotTimeout) {
  RunSettings s;
  s.scene.wheel_torque = 0.002;  // N m: cannot move 5 kg
  const RunResult r = drive_path(paper(), robot("diffbot.urdf"), kAcrossTheKitchen, s);
  EXPECT_EQ(r.status, RunStatus::Stalled) << r.message;
  EXPECT_NE(r.message.find("motors"), std::string::npos) << r.message;
  EXPECT_LT(r.sim_time, 20.0);  // diagnosed, not left to time out at 120 s
}

TEST(RealRobots, WheelsOnIceEndSlipping) {
  RunSettings s;
  s.scene.wheel_friction = 0.005;
  s.scene.wheel_torque = 1.5;  // the motors turn the wheels; the floor gives no grip
  const RunResult r = drive_path(paper(), robot("diffbot.urdf"), kAcrossTheKitchen, s);
  EXPECT_EQ(r.status, RunStatus::Slipping) << r.message;
  EXPECT_GT(r.motion.wheel_slip(), 0.3);
}

TEST(RealRobots, EachRobotsTrackingBoundSetsItsMargin) {
  for (const char* file : {"diffbot.urdf", "caster_rover.urdf", "jackal_like.urdf",
                           "turtlebot3/turtlebot3_burger.urdf"}) {
    const TrackingBound b = measure_tracking_bound(robot(file), RunSettings{});
    EXPECT_EQ(b.status, RunStatus::Success) << file;
    EXPECT_GT(b.xte_max, 0.0) << file;
    EXPECT_LT(b.xte_max, 0.15) << file;
    EXPECT_DOUBLE_EQ(b.margin, std::max(kDefaultMargin, b.xte_max + kMarginReserve)) << file;
  }
}

// A navigator that only counts how often the rollout asks it to recover.
class CountingNavigator : public Navigator {
 public:
  bool wants_scan(const Pose2&) override { return false; }
  NavDecision on_scan(const LidarScan&, const Pose2&) override { return {}; }
  NavDecision on_stuck(const Pose2&, double) override {
    ++calls;
    return {};
  }
  int calls = 0;
};

TEST(RealRobots, NoProgressIsRecoveredFromBeforeItIsStuck) {
  // "Progress" made unreachable (10 m in 2 s): every 2 s counts as stuck.
  RunSettings s;
  s.stuck_distance = 10;
  s.stuck_time = 2;
  s.recoveries = 2;
  CountingNavigator nav;
  const RunResult r =
      drive_path(paper(), robot("diffbot.urdf"), kAcrossTheKitchen, s, nullptr, &nav);
  EXPECT_EQ(r.status, RunStatus::Stuck);
  EXPECT_EQ(r.recoveries, 2);
  EXPECT_EQ(nav.calls, 2);
  EXPECT_NE(r.message.find("after 2 recovery"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace snav::sim
