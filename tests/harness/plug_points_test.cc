// The plug points swapped: a second planner (grid A*) and a second controller (plain pure
// pursuit) from examples/ drive the same query through the same loop, are called as the
// interfaces promise, and change the run; a path handed in is driven exactly as S-Nav's.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "grid_astar_planner.h"
#include "pure_pursuit_controller.h"
#include "snav/geometric/path_shortener.h"
#include "snav/harness/case_runner.h"
#include "test_support.h"

namespace snav::harness {
namespace {

CaseSpec kitchen_to_lounge() {
  CaseSpec s;
  s.scene.scene = test::source_dir() + "/scenes/snav_paper.yaml";
  s.robot = test::source_dir() + "/models/diffbot.urdf";
  s.from = "kitchen";
  s.to = "lounge";
  s.planner.iterations = 1500;
  s.planner.robot_radius = 0;
  s.replan = false;
  return s;
}

/// Counts its calls, and plans with the example's grid A*.
class CountingPlanner : public examples::GridAStarPlanner {
 public:
  explicit CountingPlanner(int* calls) : calls_(calls) {}
  planner::PlannedPath plan(const planner::PathRequest& q) override {
    ++*calls_;
    EXPECT_GT(q.radius, 0.2) << "the request carries the robot's planning radius";
    return GridAStarPlanner::plan(q);
  }

 private:
  int* calls_;
};

TEST(PlugPoints, ASecondPlannerIsDrivenAndJudgedAlike) {
  CaseRunner runner;
  const CaseSpec spec = kitchen_to_lounge();
  const CaseRunner::Outcome snav = runner.run(spec);
  ASSERT_EQ(snav.run.status, sim::RunStatus::Success);
  int calls = 0;
  runner.set_planner([&calls](const map::GlobalMap&) { return std::make_unique<CountingPlanner>(&calls); });
  const CaseRunner::Outcome grid = runner.run(spec);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(grid.result.mode, "grid_astar");
  ASSERT_EQ(grid.run.status, sim::RunStatus::Success) << grid.run.message;
  EXPECT_EQ(grid.run.contacts, 0);
  // Judged against the same optimum, which no valid path beats.
  ASSERT_TRUE(grid.optimum && snav.optimum);
  EXPECT_DOUBLE_EQ(*grid.optimum, *snav.optimum);
  // The grid keeps the radius by the SDF, exact to within its 5 cm cells' interpolation.
  EXPECT_TRUE(geometric::path_is_valid(runner.scene(spec.scene).map, grid.plan.path, grid.radius - 0.02));
  EXPECT_GE(grid.plan.length, *grid.optimum - 1e-6);
  EXPECT_NE(grid.plan.path.size(), snav.plan.path.size());
  ASSERT_TRUE(grid.result.metrics && grid.result.metrics->barn_score);
  // A planner of the runner has no semantic layer: blocked doorways are refused, not ignored.
  CaseSpec blocked = spec;
  blocked.block = {109};
  EXPECT_THROW(runner.check(blocked), std::invalid_argument);
  // An empty factory restores S-Nav.
  runner.set_planner({});
  EXPECT_EQ(runner.run(spec).result.mode, "sps");
}

/// Counts its updates (the runner owns and drops the controller after each run).
class CountingController : public examples::PurePursuitController {
 public:
  explicit CountingController(long* updates) : updates_(updates) {}
  sim::WheelCommand update(const sim::ControllerState& state) override {
    ++*updates_;
    return PurePursuitController::update(state);
  }

 private:
  long* updates_;
};

TEST(PlugPoints, ASecondControllerDrivesEveryControlStep) {
  CaseRunner runner;
  const CaseSpec spec = kitchen_to_lounge();
  const CaseRunner::Outcome own = runner.run(spec);
  ASSERT_EQ(own.run.status, sim::RunStatus::Success);
  long updates = 0;
  runner.set_controller([&updates] { return std::make_unique<CountingController>(&updates); });
  const CaseRunner::Outcome swapped = runner.run(spec);
  // The same plan, another way of tracking it: one update per control step, and one more
  // where the last says the goal is reached.
  EXPECT_EQ(swapped.plan.path.size(), own.plan.path.size());
  EXPECT_GE(static_cast<std::size_t>(updates), swapped.run.trajectory.size());
  EXPECT_LE(static_cast<std::size_t>(updates), swapped.run.trajectory.size() + 1);
  EXPECT_NE(swapped.run.sim_time, own.run.sim_time);
  // Plain pure pursuit cuts the corners S-Nav's plan takes at its margin: the judge counts
  // what the controller did, not what the plan promised.
  EXPECT_LT(swapped.result.metrics->closest_approach_m, own.result.metrics->closest_approach_m);
  // Where the way is clear it gets there.
  CaseSpec open = spec;
  open.from = "1,3";
  open.to = "4,3";
  updates = 0;
  const CaseRunner::Outcome straight = runner.run(open);
  EXPECT_EQ(straight.run.status, sim::RunStatus::Success) << straight.run.message;
  EXPECT_EQ(static_cast<std::size_t>(updates), straight.run.trajectory.size() + 1);
}

TEST(PlugPoints, AGivenPathDrivesExactlyAsTheSamePlannedOne) {
  CaseRunner runner;
  CaseSpec spec = kitchen_to_lounge();
  const CaseRunner::Outcome planned = runner.run(spec);
  ASSERT_EQ(planned.run.status, sim::RunStatus::Success);
  CaseSpec given = spec;
  given.from.clear();
  given.to.clear();
  given.path = planned.plan.path;
  const CaseRunner::Outcome o = runner.run(given);
  EXPECT_EQ(o.result.mode, "path");
  EXPECT_EQ(o.run.status, sim::RunStatus::Success);
  EXPECT_EQ(o.run.steps, planned.run.steps);
  EXPECT_DOUBLE_EQ(o.run.driven_length, planned.run.driven_length);
  EXPECT_DOUBLE_EQ(o.plan.length, planned.plan.length);
  ASSERT_TRUE(o.optimum);
  EXPECT_DOUBLE_EQ(*o.optimum, *planned.optimum);
  EXPECT_DOUBLE_EQ(*o.result.metrics->barn_score, *planned.result.metrics->barn_score);
  // Ends named and far from the path's: refused, naming the waypoint.
  given.to = "kitchen";
  try {
    runner.check(given);
    ADD_FAILURE() << "a path that does not end at --to was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("last waypoint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace snav::harness
