#include "snav/sim/regulation_functions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "snav/sim/path_tracker.h"

namespace snav::sim {
namespace {

const std::vector<map::Point> kL = {map::Point(0, 0), map::Point(4, 0), map::Point(4, 3)};

TEST(Regulation, CrossTrackAndNearestSegment) {
  EXPECT_NEAR(cross_track_error(kL, map::Point(2, 0.5)), 0.5, 1e-12);
  EXPECT_NEAR(cross_track_error(kL, map::Point(5, 2)), 1.0, 1e-12);
  EXPECT_EQ(nearest_place(kL, map::Point(2, 0.1), {}).seg, 0u);
  EXPECT_EQ(nearest_place(kL, map::Point(4.1, 2), {}).seg, 1u);
  EXPECT_EQ(nearest_place(kL, map::Point(2, 0.1), {1, 0}).seg, 1u);  // progress never goes back
}

// Out through a wall and back: 1,3 -> 4,3 -> 4,-3 -> 4,3. At the first corner the last
// segment ends where the robot is, 6 m of path further on.
const std::vector<map::Point> kOutAndBack = {map::Point(1, 3), map::Point(4, 3), map::Point(4, -3),
                                             map::Point(4, 3)};

TEST(Regulation, NearestPlaceLooksOnlyAWindowAhead) {
  // A loop whose last segment ends beside the first: 0,0 -> 4,0 -> 4,4 -> 2,0.2.
  const std::vector<map::Point> loop = {map::Point(0, 0), map::Point(4, 0), map::Point(4, 4),
                                        map::Point(2, 0.2)};
  // Unbounded, the robot on the first segment is taken to be near the end already.
  EXPECT_EQ(nearest_place(loop, map::Point(2, 0.15), {}).seg, 2u);
  // Within 1 m of path ahead of it, only the segment it is on counts ...
  const PathPlace here = nearest_place(loop, map::Point(2, 0.15), {0, 0.4}, 1.0);
  EXPECT_EQ(here.seg, 0u);
  EXPECT_NEAR(here.t, 0.5, 1e-12);
  // ... the window ends 1 m on: a robot teleported 3 m ahead is placed at its edge ...
  EXPECT_NEAR(nearest_place(loop, map::Point(3.5, 0), {0, 0.25}, 1.0).t, 0.5, 1e-12);
  // ... near the corner, the next segment is found ...
  EXPECT_EQ(nearest_place(loop, map::Point(4.05, 0.5), {0, 0.9}, 1.0).seg, 1u);
  // ... and the window starts at the place, not at its segment's start.
  const std::vector<map::Point> long_first = {map::Point(0, 0), map::Point(10, 0),
                                              map::Point(10, 1)};
  EXPECT_EQ(nearest_place(long_first, map::Point(10.05, 0.5), {0, 0.95}, 1.0).seg, 1u);
}

TEST(Regulation, NearestPlaceKeepsTheEarlierOfStretchesOverOneAnother) {
  // 1,3 -> 3.5,3 -> 3,3 -> 5,3: three segments on one line; off it by a hair, the robot is
  // equally near all three, and it is on the first.
  const std::vector<map::Point> back = {map::Point(1, 3), map::Point(3.5, 3), map::Point(3, 3),
                                        map::Point(5, 3)};
  for (double x = 3.01; x < 3.49; x += 0.01)
    EXPECT_EQ(nearest_place(back, map::Point(x, 3.0 + 1e-3), {0, 0.8}, 1.0).seg, 0u) << x;
}

TEST(Regulation, NearestPlaceFollowsAPathBackAlongItself) {
  // Out to 4,-3 and straight back: on the way back, the place moves on along the last
  // segment, never back along the one before (progress is monotone along the path).
  PathPlace at = nearest_place(kOutAndBack, map::Point(4, -2.99), {1, 0.99}, 1.0);
  at = nearest_place(kOutAndBack, map::Point(4, -2.5), at, 1.0);
  EXPECT_EQ(at.seg, 2u);
  EXPECT_NEAR(at.t, 0.5 / 6, 1e-12);
}

TEST(Regulation, RemainingLengthFromAPlace) {
  EXPECT_NEAR(remaining_length(kOutAndBack, {0, 1.0 / 3}), 2 + 6 + 6, 1e-12);
  EXPECT_NEAR(remaining_length(kOutAndBack, {2, 1}), 0.0, 1e-12);
  EXPECT_NEAR(remaining_length(kOutAndBack, {0, 1}), 12.0, 1e-12);
  EXPECT_NEAR(remaining_length({map::Point(1, 1)}, {}), 0.0, 1e-12);
}

TEST(Regulation, LookaheadWalksAlongThePath) {
  const map::Point a = lookahead_point(kL, map::Point(3, 0), 0, 0.5);
  EXPECT_NEAR(a.x(), 3.5, 1e-12);
  const map::Point b = lookahead_point(kL, map::Point(3.8, 0), 0, 0.5);  // round the corner
  EXPECT_NEAR(b.x(), 4.0, 1e-12);
  EXPECT_NEAR(b.y(), 0.3, 1e-12);
  const map::Point c = lookahead_point(kL, map::Point(4, 2.9), 1, 1.0);  // clamped to the end
  EXPECT_NEAR(c.y(), 3.0, 1e-12);
}

TEST(Regulation, PursuitCurvatureAndHeading) {
  // A target 1 m ahead and 1 m left: the circle through both has radius 1.
  EXPECT_NEAR(pursuit_curvature({0, 0, 0}, map::Point(1, 1)), 1.0, 1e-12);
  EXPECT_NEAR(pursuit_curvature({0, 0, M_PI / 2}, map::Point(-1, 1)), 1.0, 1e-12);
  EXPECT_NEAR(pursuit_curvature({0, 0, 0}, map::Point(2, 0)), 0.0, 1e-12);
  EXPECT_NEAR(heading_error({0, 0, 0}, map::Point(-1, 0)), M_PI, 1e-12);
  EXPECT_NEAR(heading_error({0, 0, 3.0}, map::Point(-1, -0.2)),
              std::atan2(-0.2, -1) - 3.0 + 2 * M_PI, 1e-12);
}

TEST(Regulation, SpeedLimitsRatesAndWheels) {
  EXPECT_DOUBLE_EQ(regulated_speed(0.5, 0.1, 0.5, 10, 0.6, 0.05), 0.5);
  EXPECT_DOUBLE_EQ(regulated_speed(0.5, 4.0, 0.5, 10, 0.6, 0.05),
                   0.5 * 0.25 / 0.5);                                       // radius 0.25 < 0.5
  EXPECT_DOUBLE_EQ(regulated_speed(0.5, 0.0, 0.5, 0.3, 0.6, 0.05), 0.25);   // approaching the goal
  EXPECT_DOUBLE_EQ(regulated_speed(0.5, 0.0, 0.5, 0.01, 0.6, 0.05), 0.05);  // not below v_min
  EXPECT_DOUBLE_EQ(rate_limit(0.0, 1.0, 2.0, 0.1), 0.2);
  EXPECT_DOUBLE_EQ(rate_limit(1.0, 0.0, 2.0, 0.1), 0.8);
  const auto [l, r] = wheel_speeds(0.5, 1.0, 0.2, 0.05);
  EXPECT_DOUBLE_EQ(l, (0.5 - 0.1) / 0.05);
  EXPECT_DOUBLE_EQ(r, (0.5 + 0.1) / 0.05);
}

TrackerSettings tracker_at(double max_speed) {
  TrackerSettings s;
  s.max_speed = max_speed;
  return s;
}

TEST(PathTracker, TurnsOnTheSpotThenDrivesAndStopsAtTheGoal) {
  const TrackerSettings s = tracker_at(0.5);
  PathTracker t({map::Point(0, 0), map::Point(0, 2)}, s);  // the path runs along +y
  VelocityCommand c = t.update({0, 0, 0}, 0.02);           // facing +x: 90 degrees off
  EXPECT_DOUBLE_EQ(c.v, 0.0);
  EXPECT_GT(c.w, 0.0);
  for (int k = 0; k < 200; ++k) c = t.update({0, 0.5, M_PI / 2}, 0.02);
  EXPECT_NEAR(c.v, s.max_speed, 1e-9);
  EXPECT_NEAR(c.w, 0.0, 1e-9);
  // Driven on to the goal (a place on the path moves at most search_distance an update).
  for (double y = 0.5; y < 1.95; y += 0.01) c = t.update({0, y, M_PI / 2}, 0.02);
  c = t.update({0, 1.95, M_PI / 2}, 0.02);
  EXPECT_TRUE(c.at_goal);
  EXPECT_THROW(PathTracker({map::Point(0, 0)}, s), std::invalid_argument);
}

TEST(PathTracker, ANewPathBehindIsTakenUpStoppedAndFacingIt) {
  const TrackerSettings s = tracker_at(0.5);
  PathTracker t({map::Point(0, 0), map::Point(5, 0)}, s);  // along +x
  VelocityCommand c;
  for (int k = 0; k < 200; ++k) c = t.update({1, 0, 0}, 0.02);
  ASSERT_NEAR(c.v, s.max_speed, 1e-9);
  // A replan: the new path goes back along -x, then turns off 45 degrees (a doorway).
  t.replace_path({map::Point(1, 0), map::Point(-1, 0), map::Point(-2, 1)});
  // First it brakes straight (no turning while it still rolls) ...
  int braking = 0;
  for (c = t.update({1, 0, 0}, 0.02); c.v > 0.01; c = t.update({1, 0, 0}, 0.02), ++braking)
    EXPECT_NEAR(c.w, 0.0, 1e-9);
  EXPECT_NEAR(braking, s.max_speed / s.max_accel / 0.02, 2);
  // ... then turns on the spot until it faces the new path within 0.2 rad ...
  c = t.update({1, 0, 0.3}, 0.02);
  EXPECT_DOUBLE_EQ(c.v, 0.0);
  c = t.update({1, 0, M_PI - 0.5}, 0.02);  // 0.5 rad off: still turning, not rolling
  EXPECT_DOUBLE_EQ(c.v, 0.0);
  EXPECT_GT(std::abs(c.w), 0.0);
  // ... and drives once it does.
  for (int k = 0; k < 50; ++k) c = t.update({1, 0, M_PI}, 0.02);
  EXPECT_GT(c.v, 0.1);
}

TEST(PathTracker, ThePathsEndPassedOnTheWayIsNoGoal) {
  PathTracker t(kOutAndBack, tracker_at(0.5));
  VelocityCommand c;
  for (int k = 0; k < 100; ++k) c = t.update({2, 3, 0}, 0.02);
  // At the goal point, but 12 m of path before it: drive on, turning south.
  c = t.update({4, 3, 0}, 0.02);
  EXPECT_FALSE(c.at_goal);
  for (int k = 0; k < 50; ++k) c = t.update({4, 3, 0}, 0.02);
  EXPECT_LT(c.w, 0.0) << "the tracker must turn right, towards 4,-3";
  // Having driven down and back up, the goal counts.
  for (double y = 3; y > -2.9; y -= 0.05) c = t.update({4, y, -M_PI / 2}, 0.02);
  for (double y = -2.9; y < 2.95; y += 0.05) c = t.update({4, y, M_PI / 2}, 0.02);
  EXPECT_TRUE(c.at_goal);
}

TEST(PathTracker, AShortLastSegmentStillEndsAtTheGoal) {
  // The last segment (3 cm) is shorter than the goal tolerance.
  PathTracker t({map::Point(0, 0), map::Point(2, 0), map::Point(2, 0.03)}, tracker_at(0.5));
  VelocityCommand c;
  for (int k = 0; k < 100; ++k) c = t.update({1, 0, 0}, 0.02);
  c = t.update({1.95, 0, 0}, 0.02);
  EXPECT_TRUE(c.at_goal);
}

TEST(PathTracker, AFastRobotIsNotHeldToTheDefaultSpeedOnAStraight) {
  PathTracker t({map::Point(0, 0), map::Point(20, 0)}, tracker_at(1.2));
  VelocityCommand c;
  for (int k = 0; k < 300; ++k) c = t.update({2, 0, 0}, 0.02);
  EXPECT_NEAR(c.v, 1.2, 1e-9);
}

TEST(PathTracker, NeedsASpeedFromTheRobotOrTheUser) {
  // 0 means "the robot's": fit_tracker resolves it; the tracker itself refuses it.
  EXPECT_THROW(PathTracker({map::Point(0, 0), map::Point(1, 0)}, TrackerSettings{}),
               std::invalid_argument);
}

TEST(Regulation, BendRadiusOfAnArcAndOfAStraight) {
  std::vector<map::Point> arc;
  for (int k = 0; k <= 100; ++k) {
    const double a = M_PI * k / 100;
    arc.emplace_back(0.4 * std::cos(a), 0.4 * std::sin(a));
  }
  EXPECT_NEAR(path_bend_radius(arc, arc[10], 10, 0.3), 0.4, 0.01);
  EXPECT_TRUE(std::isinf(path_bend_radius(kL, map::Point(1, 0), 0, 0.5)));  // straight ahead
  // A path that turns straight back is the tightest bend there is, not a straight.
  const std::vector<map::Point> hairpin = {map::Point(0, 0), map::Point(1, 0), map::Point(0, 0)};
  EXPECT_DOUBLE_EQ(path_bend_radius(hairpin, map::Point(0.5, 0), 0, 1.0), 0.0);
  // A sharp corner within the span reads as a tight bend.
  EXPECT_LT(path_bend_radius(kL, map::Point(3.8, 0), 0, 0.4), 0.3);
}

TEST(Regulation, CornerLookaheadKeepsPurePursuitsCutWithinItsBound) {
  // Pure pursuit on a circle of radius R with lookahead L settles on radius sqrt(R^2 - L^2):
  // the lookahead given for a cut c must give exactly that cut.
  for (double R : {0.3, 0.5, 1.0, 3.0})
    for (double cut : {0.02, 0.04}) {
      const double L = corner_lookahead(R, cut);
      EXPECT_NEAR(R - std::sqrt(R * R - L * L), cut, 1e-9) << R << " " << cut;
    }
  EXPECT_TRUE(std::isinf(corner_lookahead(std::numeric_limits<double>::infinity(), 0.04)));
}

TEST(Regulation, ProximitySlowsNearObstaclesButNotBelowItsFloor) {
  EXPECT_DOUBLE_EQ(proximity_speed(0.5, 1.0, 0.25, 0.4), 0.5);   // far: untouched
  EXPECT_DOUBLE_EQ(proximity_speed(0.5, 0.2, 0.25, 0.4), 0.4);   // scaled with clearance
  EXPECT_DOUBLE_EQ(proximity_speed(0.5, 0.01, 0.25, 0.4), 0.2);  // floored
  EXPECT_DOUBLE_EQ(proximity_speed(0.5, 0.01, 0.0, 0.4), 0.5);   // switched off
}

TEST(PathTracker, SlowsForABendAheadAndTakesItWithinTheCut) {
  // A U-turn of radius 0.4 m after 3 m of straight: the tracker, stepped along its own
  // commands (a perfect robot), stays within the corner cut plus a little.
  std::vector<map::Point> path = {map::Point(0, 0), map::Point(3, 0)};
  for (int k = 1; k <= 60; ++k) {
    const double a = -M_PI / 2 + M_PI * k / 60;
    path.emplace_back(3 + 0.4 * std::cos(a), 0.4 + 0.4 * std::sin(a));
  }
  path.emplace_back(0, 0.8);
  PathTracker t(path, tracker_at(0.5));
  Pose2 p{0, 0, 0};
  double worst = 0, v_in_bend = 1;
  for (int k = 0; k < 3000; ++k) {
    const VelocityCommand c = t.update(p, 0.02);
    if (c.at_goal) break;
    p.x += c.v * std::cos(p.yaw) * 0.02;
    p.y += c.v * std::sin(p.yaw) * 0.02;
    p.yaw += c.w * 0.02;
    worst = std::max(worst, cross_track_error(path, map::Point(p.x, p.y)));
    if (p.x > 3.0 && c.v > 0) v_in_bend = std::min(v_in_bend, c.v);  // rolling in the bend
  }
  EXPECT_LT(worst, TrackerSettings{}.corner_cut + 0.01);
  EXPECT_LT(v_in_bend, 0.35);  // slowed for the bend, not taken at 0.5 m/s
}

}  // namespace
}  // namespace snav::sim
