#include "snav/sim/motion_monitor.h"

#include <gtest/gtest.h>

namespace snav::sim {
namespace {

// Feeds `seconds` of one sample at 50 Hz; returns the first fault and when it came.
std::pair<MotionFault, double> feed(MotionMonitor& m, MotionSample s, double seconds) {
  s.dt = 0.02;
  for (int k = 0; k * 0.02 < seconds; ++k)
    if (const MotionFault f = m.add(s); f != MotionFault::None) return {f, k * 0.02};
  return {MotionFault::None, seconds};
}

TEST(MotionMonitor, ARobotThatFollowsHasNoFaultAndNoSlip) {
  MotionMonitor m(MotionSettings{}, 0.3);
  MotionSample s{0, 0.5, 0, 0.5, 0, 0.5, 0.5};
  EXPECT_EQ(feed(m, s, 20).first, MotionFault::None);
  const MotionFigures f = m.figures();
  EXPECT_NEAR(f.speed_ratio(), 1.0, 1e-9);
  EXPECT_NEAR(f.wheel_slip(), 0.0, 1e-9);
  EXPECT_NEAR(f.straight_time, 19.5, 0.1);  // steady for 0.5 s before it counts
  EXPECT_NEAR(m.speed(), 0.5, 1e-3);
}

TEST(MotionMonitor, WheelsSpinningUnderAStillRobotIsSlipping) {
  MotionMonitor m(MotionSettings{}, 0.3);
  const auto [fault, at] = feed(m, {0, 0.5, 0, 0.02, 0, 0.5, 0.5}, 20);
  EXPECT_EQ(fault, MotionFault::Slipping);
  EXPECT_GE(at, MotionSettings{}.fault_time);  // it has to last
  EXPECT_LT(at, MotionSettings{}.fault_time + 3);
  EXPECT_GT(m.figures().wheel_slip(), 0.9);
  EXPECT_NE(m.describe(fault).find("slip"), std::string::npos);
}

TEST(MotionMonitor, WheelsThatDoNotTurnAreStalled) {
  MotionMonitor m(MotionSettings{}, 0.3);
  const auto [fault, at] = feed(m, {0, 0.5, 0, 0.0, 0, 0.01, 0.01}, 20);
  EXPECT_EQ(fault, MotionFault::Stalled);
  EXPECT_NE(m.describe(fault).find("motors"), std::string::npos);
}

TEST(MotionMonitor, ASkidSteersSlidingTurnIsNoFault) {
  // Turning on the spot as commanded while its wheels spin twice as fast as a rolling
  // model says: the robot follows its command, so nothing is wrong.
  MotionMonitor m(MotionSettings{}, 0.5);
  const double w = 1.0, rim = 2 * w * 0.25;
  EXPECT_EQ(feed(m, {0, 0, w, 0, w, -rim, rim}, 20).first, MotionFault::None);
  EXPECT_GT(m.figures().wheel_slip(), 0.4);  // but the slip figure shows the sliding
  EXPECT_DOUBLE_EQ(m.figures().straight_time, 0.0);  // a turn is no straight stretch
}

TEST(MotionMonitor, ABriefSlipIsForgiven) {
  MotionMonitor m(MotionSettings{}, 0.3);
  feed(m, {0, 0.5, 0, 0.5, 0, 0.5, 0.5}, 5);
  EXPECT_EQ(feed(m, {0, 0.5, 0, 0.0, 0, 0.5, 0.5}, 1.0).first, MotionFault::None);
  EXPECT_EQ(feed(m, {0, 0.5, 0, 0.5, 0, 0.5, 0.5}, 10).first, MotionFault::None);
}

TEST(MotionMonitor, SettingsAreChecked) {
  MotionSettings s;
  s.follow_fraction = 1.5;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  EXPECT_THROW(MotionMonitor(s, 0.3), std::invalid_argument);
}

}  // namespace
}  // namespace snav::sim
