#include "snav/sim/turn_rate_loop.h"

#include <gtest/gtest.h>

#include <cmath>

namespace snav::sim {
namespace {

TEST(TurnRateLoop, IdleWhenTheRobotTurnsAsCommanded) {
  TurnRateLoop loop(TurnRateLoopSettings{});
  for (int k = 0; k < 500; ++k) EXPECT_DOUBLE_EQ(loop.update(0.8, 0.8, 0.02), 0.8);
}

TEST(TurnRateLoop, MakesUpForARobotThatTurnsAtHalfTheRate) {
  // The plant turns at half what its wheels are commanded (a skid steer sliding): the loop
  // raises the wheels' turn rate until the robot's matches the command.
  TurnRateLoop loop(TurnRateLoopSettings{});
  double measured = 0;
  for (int k = 0; k < 500; ++k) measured = 0.5 * loop.update(0.6, measured, 0.02);
  EXPECT_NEAR(measured, 0.6, 0.01);
}

TEST(TurnRateLoop, TheCorrectionIsBounded) {
  TurnRateLoopSettings s;
  TurnRateLoop loop(s);
  double out = 0;
  for (int k = 0; k < 1000; ++k) out = loop.update(0.5, 0.0, 0.02);  // a robot that never turns
  EXPECT_NEAR(out, 0.5 + s.max_boost * 0.5 + 0.2, 1e-9);
  s.ki = -1;
  EXPECT_THROW(TurnRateLoop{s}, std::invalid_argument);
}

}  // namespace
}  // namespace snav::sim
