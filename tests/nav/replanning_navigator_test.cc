// The robot meets closed doors in MuJoCo, sees them with its lidar, and mends its plan.
#include "snav/nav/replanning_navigator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "snav/semantic/endpoint.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sim/rollout.h"
#include "snav/sim/urdf_importer.h"
#include "test_support.h"

namespace snav::nav {
namespace {

const map::GlobalMap& paper() {
  static const map::GlobalMap m = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml").scene);
  return m;
}
const sim::RobotModel& diffbot() {
  static const sim::RobotModel r = sim::import_urdf(test::source_dir() + "/models/diffbot.urdf");
  return r;
}

struct Outcome {
  planner::Plan initial;
  sim::RunResult run;
  std::vector<Detection> detections;
  std::vector<Replan> replans;
};

Outcome drive(const char* from, const char* to, const std::vector<sim::DoorEvent>& doors) {
  planner::PlannerSettings ps;
  ps.iterations = 1500;
  ps.seed = 3;
  ps.robot_radius = diffbot().footprint_radius + 0.08;
  planner::SnavPlanner planner(paper(), ps);
  Outcome o;
  o.initial = planner.plan(semantic::resolve_endpoint(from, paper()),
                           semantic::resolve_endpoint(to, paper()));
  EXPECT_EQ(o.initial.status, planner::PlanStatus::Success);
  ReplanningNavigator nav(paper(), planner, o.initial, {});
  sim::RunSettings rs;
  rs.door_events = doors;
  o.run = sim::drive_path(paper(), diffbot(), o.initial.path, rs, nullptr, &nav);
  o.detections = nav.detections();
  o.replans = nav.replans();
  return o;
}

bool on_route(const planner::Plan& p, sgraph::Id door) {
  for (sgraph::Id d : p.route.doorways)
    if (d == door) return true;
  return false;
}

TEST(ReplanningNavigator, DoorOnTheRouteClosesAheadDetourThroughTheOtherRoute) {
  const Outcome base = drive("kitchen", "lounge", {});
  ASSERT_TRUE(on_route(base.initial, 106));
  ASSERT_EQ(base.run.status, sim::RunStatus::Success);
  EXPECT_TRUE(base.detections.empty());  // nothing closed: nothing seen closed
  const Outcome o = drive("kitchen", "lounge", {{106, 0.0, true, 2.5}});
  ASSERT_EQ(o.run.door_log.size(), 1u);  // it closed, as the robot came near
  ASSERT_EQ(o.detections.size(), 1u);
  EXPECT_EQ(o.detections[0].doorway, 106);
  EXPECT_GE(o.detections[0].time, o.run.door_log[0].time);
  // Seen within a few scans once in sight (the robot comes at the doorway along the corridor).
  EXPECT_LT(o.detections[0].time - o.run.door_log[0].time, 1.5);
  ASSERT_EQ(o.replans.size(), 1u);
  EXPECT_EQ(o.replans[0].status, planner::PlanStatus::Success);
  EXPECT_GE(o.replans[0].reused, 1);  // the lounge's subproblem, unchanged by the cut
  EXPECT_EQ(o.run.status, sim::RunStatus::Success) << o.run.message;
  EXPECT_EQ(o.run.contacts, 0);
  EXPECT_GT(o.run.driven_length, base.run.driven_length + 2.0);  // round through the lab
}

TEST(ReplanningNavigator, EveryDoorOutOfTheGoalRoomClosedEndsNoRouteStopped) {
  // The lounge has one doorway, 109.
  const Outcome o = drive("kitchen", "lounge", {{109, 0.0, true, 2.5}});
  EXPECT_EQ(o.run.status, sim::RunStatus::NoRoute) << o.run.message;
  ASSERT_EQ(o.detections.size(), 1u);
  EXPECT_EQ(o.detections[0].doorway, 109);
  EXPECT_EQ(o.run.contacts, 0);
  // Stopped: the last second of the trajectory barely moves.
  const auto& t = o.run.trajectory;
  ASSERT_GT(t.size(), 60u);
  const sim::Pose2 a = t[t.size() - 30], b = t.back();
  EXPECT_LT(std::hypot(b.x - a.x, b.y - a.y), 0.05);
}

TEST(ReplanningNavigator, DoorThatReopens) {
  // Shut at the start, open again long before the robot is near: never seen, no detour.
  const Outcome early = drive("kitchen", "lounge", {{106, 0.0, true, 0}, {106, 5.0, false, 0}});
  EXPECT_EQ(early.run.status, sim::RunStatus::Success);
  EXPECT_TRUE(early.detections.empty());
  EXPECT_EQ(early.run.door_log.size(), 2u);
  // Shut as the robot comes, open again 3 s later: seen, cut, and the detour stands (a cut
  // doorway stays cut for the rest of the run).
  const Outcome late = drive("kitchen", "lounge", {{106, 0.0, true, 2.5}, {106, 0.0, false, 1.0}});
  EXPECT_EQ(late.run.status, sim::RunStatus::Success) << late.run.message;
  EXPECT_EQ(late.run.contacts, 0);
}

TEST(ReplanningNavigator, SameSeedSameRun) {
  const Outcome a = drive("kitchen", "lounge", {{106, 0.0, true, 2.5}});
  const Outcome b = drive("kitchen", "lounge", {{106, 0.0, true, 2.5}});
  EXPECT_EQ(a.run.steps, b.run.steps);
  EXPECT_DOUBLE_EQ(a.run.driven_length, b.run.driven_length);
  ASSERT_EQ(a.detections.size(), b.detections.size());
  EXPECT_DOUBLE_EQ(a.detections[0].time, b.detections[0].time);
}

}  // namespace
}  // namespace snav::nav
