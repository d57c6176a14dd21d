#include "snav/geometric/geometric_planner.h"

#include <gtest/gtest.h>

#include "snav/geometric/path_shortener.h"
#include "snav/geometric/planner_registry.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::geometric {
namespace {

map::GlobalMap two_rooms() {
  return map::GlobalMap::build(sgraph::parse_scene(test::two_room_scene(), "t.yaml").scene);
}

GeometricProblem problem(const PlanningRegion& r, Validity v) {
  GeometricProblem p;
  p.start = map::Point(1.0, 1.0);
  p.goal =
      map::Point(7.0, 0.5);  // the straight line hits the wall: the path must bend through the door
  p.region = &r;
  p.validity = v;
  p.iterations = 3000;
  p.seed = 5;
  return p;
}

TEST(GeometricPlanner, SolvesThroughTheDoorwayInBothValidities) {
  const map::GlobalMap m = two_rooms();
  const PlanningRegion f_r = PlanningRegion::from_map(m, {1, 2}, {100}, 0.5);
  const PlanningRegion box = PlanningRegion::from_box(m.bounds());
  for (const auto& [region, validity] :
       {std::pair{&f_r, Validity::Region}, std::pair{&box, Validity::Sdf}}) {
    const GeometricResult r = solve(m, problem(*region, validity));
    ASSERT_TRUE(r.solved);
    EXPECT_GT(r.samples, 100);
    EXPECT_GT(r.validity_checks, r.samples);
    EXPECT_NEAR(r.path.front().x(), 1.0, 1e-12);
    EXPECT_NEAR(r.path.back().x(), 7.0, 1e-12);
    EXPECT_TRUE(path_is_valid(m, r.path, 0.2 - 1e-3));
    EXPECT_GT(r.length, std::hypot(6.0, 0.5) + 0.01);
  }
}

TEST(GeometricPlanner, SameSeedSamePath) {
  const map::GlobalMap m = two_rooms();
  const PlanningRegion f_r = PlanningRegion::from_map(m, {1, 2}, {100}, 0.5);
  const GeometricResult a = solve(m, problem(f_r, Validity::Region));
  const GeometricResult b = solve(m, problem(f_r, Validity::Region));
  ASSERT_TRUE(a.solved);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t k = 0; k < a.path.size(); ++k) {
    EXPECT_DOUBLE_EQ(a.path[k].x(), b.path[k].x());
    EXPECT_DOUBLE_EQ(a.path[k].y(), b.path[k].y());
  }
  EXPECT_EQ(a.samples, b.samples);
}

TEST(GeometricPlanner, EveryNamedPlannerSolves) {
  const map::GlobalMap m = two_rooms();
  const PlanningRegion f_r = PlanningRegion::from_map(m, {1, 2}, {100}, 0.5);
  for (const char* name : {"informedrrtstar", "rrtstar", "rrtconnect", "bitstar", "prmstar"}) {
    GeometricProblem p = problem(f_r, Validity::Region);
    p.planner = name;  // iteration-bounded: a loaded CI machine must not fail the test
    const GeometricResult r = solve(m, p);
    EXPECT_TRUE(r.solved) << name;
    EXPECT_GT(r.samples, 0) << name;
    EXPECT_TRUE(path_is_valid(m, r.path, 0.2 - 1e-3)) << name;
  }
}

TEST(GeometricPlanner, EndpointWithoutClearanceIsUnsolvedNotAnError) {
  const map::GlobalMap m = two_rooms();
  const PlanningRegion f_r = PlanningRegion::from_map(m, {1, 2}, {100}, 0.5);
  GeometricProblem p = problem(f_r, Validity::Region);
  p.start = map::Point(0.05, 1.0);
  EXPECT_FALSE(solve(m, p).solved);
  p.planner = "nonsense";
  p.start = map::Point(1.0, 1.0);
  EXPECT_THROW(solve(m, p), std::invalid_argument);
}

// The doorway at x = 4.1 is 0.9 m wide (y 1.05..1.95): a 0.2 m robot's centre crosses it
// anywhere on y 1.26..1.74 with a centimetre to spare.
const GoalOpening kOpening{map::Point(4.1, 1.26), map::Point(4.1, 1.74)};

TEST(GeometricPlanner, AVisibleGoalIsTheStraightLineWithoutSampling) {
  const map::GlobalMap m = two_rooms();
  const PlanningRegion f_r = PlanningRegion::from_map(m, {1}, {100}, 0.5);
  GeometricProblem p = problem(f_r, Validity::Region);
  p.start = map::Point(2.0, 1.4);
  p.goal = map::Point(4.1, 1.5);
  p.goal_opening = kOpening;
  const GeometricResult r = solve(m, p);
  ASSERT_TRUE(r.solved);
  EXPECT_TRUE(r.straight);
  EXPECT_EQ(r.samples, 0);
  ASSERT_EQ(r.path.size(), 2u);
  EXPECT_NEAR(r.path.back().x(), 4.1, 1e-12);
  EXPECT_NEAR(r.path.back().y(), 1.4, 1e-12) << "the opening's nearest point, not its centre";
  p.stop_when_straight = false;  // the paper's protocol samples anyway
  const GeometricResult sampled = solve(m, p);
  EXPECT_FALSE(sampled.straight);
  EXPECT_GT(sampled.samples, 0);
}

// A 0.43 m robot from `start` to `opening` (the 2 cm of a 0.9 m doorway its centre can
// cross, centred on `goal`), with 40 iterations of sampling: too few to line up with the slot.
GeometricResult solve_narrow(const map::GlobalMap& m, const PlanningRegion& f_r,
                             const map::Point& start, const map::Point& goal,
                             const GoalOpening& opening) {
  GeometricProblem p = problem(f_r, Validity::Region);
  p.radius = 0.43;
  p.iterations = 40;
  p.start = start;
  p.goal = goal;
  p.goal_opening = opening;
  return solve(m, p);
}

TEST(GeometricPlanner, ANarrowOpeningSamplingMissesIsApproachedAlongItsNormal) {
  // A 0.43 m robot in the 0.9 m doorway: its centre crosses on y 1.47..1.53 only. From a
  // start low and to the side, 40 iterations of sampling do not line up with the slot; the
  // straight approach through a point in front of it does, and the result says so.
  const map::GlobalMap m = two_rooms();
  const PlanningRegion f_r = PlanningRegion::from_map(m, {1}, {100}, 0.5);
  const GeometricResult r =
      solve_narrow(m, f_r, map::Point(1.0, 0.6), map::Point(4.1, 1.5),
                   GoalOpening{map::Point(4.1, 1.49), map::Point(4.1, 1.51)});
  ASSERT_TRUE(r.solved);
  EXPECT_TRUE(r.approached);
  EXPECT_FALSE(r.straight);
  ASSERT_EQ(r.path.size(), 3u);
  EXPECT_NEAR(r.path.back().x(), 4.1, 1e-9);
  EXPECT_NEAR(r.path[1].y(), 1.5, 1e-9);  // in front of the opening, on its normal
  EXPECT_LT(r.path[1].x(), 4.1);          // on the start's side
  EXPECT_TRUE(path_is_valid(m, r.path, 0.43 - 1e-3));
}

TEST(GeometricPlanner, AStartInADoorwaysSlotLeavesItBeforeTheApproach) {
  // The previous subproblem ended in doorway 100's slot; this one crosses room 2 to the
  // slot of doorway 101 (both 0.9 m, the robot 0.43 m): the start must leave its own slot
  // first, along its normal.
  const map::GlobalMap m = map::GlobalMap::build(
      sgraph::parse_scene(
          test::scene_yaml({test::rect_room_yaml(1, 0, 4, 0, 3), test::rect_room_yaml(2, 4.2, 8, 0, 3),
                            test::rect_room_yaml(3, 4.2, 8, 3.2, 6)},
                           {test::doorway_yaml(100, 1, 2, 4.1, 1.5),
                            test::doorway_yaml(101, 2, 3, 6.0, 3.1)}),
          "t.yaml")
          .scene);
  const PlanningRegion f_r = PlanningRegion::from_map(m, {2}, {100, 101}, 0.5);
  const GeometricResult r =
      solve_narrow(m, f_r, map::Point(4.1, 1.5), map::Point(6.0, 3.1),
                   GoalOpening{map::Point(5.99, 3.1), map::Point(6.01, 3.1)});
  ASSERT_TRUE(r.solved);
  EXPECT_TRUE(r.approached);
  EXPECT_EQ(r.path.size(), 4u);  // out of the slot, in front of the opening, in
  EXPECT_TRUE(path_is_valid(m, r.path, 0.43 - 1e-3));
}

TEST(GeometricPlanner, AGoalOpeningIsReachedAnywhereAlongIt) {
  const map::GlobalMap m = two_rooms();
  const PlanningRegion f_r = PlanningRegion::from_map(m, {1}, {100}, 0.5);
  GeometricProblem p = problem(f_r, Validity::Region);
  p.start = map::Point(1.0, 0.3);  // low in the room: the jamb hides the opening's bottom end
  p.goal = map::Point(4.1, 1.5);
  p.goal_opening = kOpening;
  const GeometricResult r = solve(m, p);
  ASSERT_TRUE(r.solved);
  EXPECT_FALSE(r.straight);
  EXPECT_NEAR(r.path.back().x(), 4.1, 1e-9);
  EXPECT_GE(r.path.back().y(), 1.26 - 1e-9);
  EXPECT_LE(r.path.back().y(), 1.74 + 1e-9);
  EXPECT_TRUE(path_is_valid(m, r.path, 0.2 - 1e-3));
  // Never longer than the same problem ending at the centre, by more than sampling noise.
  p.goal_opening.reset();
  const GeometricResult centre = solve(m, p);
  ASSERT_TRUE(centre.solved);
  EXPECT_LT(r.length, centre.length + 0.05);
}

TEST(GeometricPlanner, EveryNamedPlannerReachesAGoalOpening) {
  // BIT* takes every goal sample into its graph as it sets up: with the opening's million
  // samples its set-up never ended, whatever the budget.
  const map::GlobalMap m = two_rooms();
  const PlanningRegion f_r = PlanningRegion::from_map(m, {1}, {100}, 0.5);
  for (const std::string& name : planner_names()) {
    GeometricProblem p = problem(f_r, Validity::Region);
    p.start = map::Point(1.0, 0.3);
    p.goal = map::Point(4.1, 1.5);
    p.goal_opening = kOpening;
    p.planner = name;
    p.iterations = 0;
    p.time_budget = 0.2;
    const GeometricResult r = solve(m, p);
    EXPECT_TRUE(r.solved) << name;
    EXPECT_LT(r.seconds, 5.0) << name << ": set-up and planning far beyond the budget";
  }
}

}  // namespace
}  // namespace snav::geometric
