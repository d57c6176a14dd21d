#include "snav/sim/path_progress.h"

#include <gtest/gtest.h>

namespace snav::sim {
namespace {

// Out through a wall and back: 1,3 -> 4,3 -> 4,-3 -> 4,3.
const std::vector<map::Point> kOutAndBack = {map::Point(1, 3), map::Point(4, 3), map::Point(4, -3),
                                             map::Point(4, 3)};

TEST(PathProgress, AGoalReachedWithoutTheDetourLeavesItUndriven) {
  PathProgress p;
  p.start(kOutAndBack);
  EXPECT_DOUBLE_EQ(p.remaining(), 15.0);
  for (double x = 1; x <= 4.001; x += 0.01) p.update(map::Point(x, 3));
  EXPECT_NEAR(p.remaining(), 12.0, 1e-6);  // at the goal point, 12 m of path to go
  EXPECT_NEAR(p.covered(), 3.0, 1e-6);
}

TEST(PathProgress, FollowsAPathThatTurnsBackOnItselfToItsEnd) {
  PathProgress p;
  p.start(kOutAndBack);
  for (double x = 1; x <= 4; x += 0.01) p.update(map::Point(x, 3));
  for (double y = 3; y >= -3; y -= 0.01) p.update(map::Point(4, y));
  for (double y = -3; y <= 3.001; y += 0.01) p.update(map::Point(4, y));
  EXPECT_LT(p.remaining(), 0.02);
  EXPECT_NEAR(p.covered(), 15.0, 0.02);
}

TEST(PathProgress, NeverGoesBackAndCountsEveryPathTakenUp) {
  PathProgress p;
  p.start({map::Point(0, 0), map::Point(10, 0)});
  for (double x = 0; x <= 5; x += 0.05) p.update(map::Point(x, 0.1));
  p.update(map::Point(2, 0));  // backed off: the progress stays
  EXPECT_NEAR(p.covered(), 5.0, 1e-6);
  p.start({map::Point(2, 0), map::Point(2, 4)});  // a replan from where it is
  for (double y = 0; y <= 4.001; y += 0.05) p.update(map::Point(2, y));
  EXPECT_NEAR(p.covered(), 9.0, 1e-6);
  EXPECT_LT(p.remaining(), 1e-6);
}

TEST(PathProgress, AJumpBeyondTheWindowIsNotProgress) {
  PathProgress p(2.0);
  p.start({map::Point(0, 0), map::Point(10, 0)});
  p.update(map::Point(9, 0));  // teleported: only 2 m of path count
  EXPECT_NEAR(p.covered(), 2.0, 1e-9);
}

TEST(PathProgress, AShortReversalPassedOverIsLeftUndriven) {
  // 1,3 -> 3.5,3 -> 3,3 -> 5,3: driven straight from 1 to 5, the 0.5 m back and 0.5 m
  // forth are not driven, and 1 m of path stays left at the end.
  PathProgress p;
  p.start({map::Point(1, 3), map::Point(3.5, 3), map::Point(3, 3), map::Point(5, 3)});
  for (double x = 1; x <= 5.001; x += 0.01) p.update(map::Point(x, 3.02));
  EXPECT_GT(p.remaining(), 0.9);
}

}  // namespace
}  // namespace snav::sim
