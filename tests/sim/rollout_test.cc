// MJCF extrusion and physics-in-the-loop runs on the bundled scenes.
#include "snav/sim/rollout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include "sim/sim_test_scenes.h"
#include "snav/geometric/path_shortener.h"
#include "snav/planner/snav_planner.h"
#include "snav/semantic/endpoint.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sim/mujoco_world.h"
#include "snav/sim/urdf_importer.h"
#include "test_support.h"

namespace snav::sim {
namespace {

using test_scenes::paper;
const RobotModel& diffbot() {
  static const RobotModel r = import_urdf(test::source_dir() + "/models/diffbot.urdf");
  return r;
}

TEST(MjcfBuilder, EveryBundledSceneCompilesWithoutWarnings) {
  for (const char* scene : {"/scenes/snav_paper.yaml", "/scenes/large_building.yaml",
                            "/scenes/graph/apartment_graph.yaml"}) {
    const map::GlobalMap m =
        map::GlobalMap::build(sgraph::load_scene(test::source_dir() + scene).scene);
    const std::string xml = build_mjcf(
        m, {}, RobotPlacement{&diffbot(), m.rooms()[0].center.x(), m.rooms()[0].center.y(), 0});
    ModelPtr model = load_model_from_xml(xml);
    EXPECT_TRUE(take_mujoco_warnings().empty()) << scene;
    EXPECT_EQ(model->nmocap, static_cast<int>(m.doorways().size())) << scene;
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_GEOM, "floor"), 0);
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_ACTUATOR, "wheel_left"), 0);
  }
  const map::GlobalMap& m = paper();
  ModelPtr model = load_model_from_xml(build_mjcf(m, {}));
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_GEOM, "room_1_kitchen"), 0);  // room names as MJCF names
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_BODY, "door_100"), 0);
}

TEST(MjcfBuilder, MalformedMjcfIsAnErrorNotAnExit) {
  EXPECT_THROW(load_model_from_xml("<mujoco><worldbody><geom type='box'/></worldbody>"), SimError);
}

TEST(Rollout, StraightDriveOfAKnownLength) {
  RunSettings s;
  const std::vector<map::Point> path = {map::Point(1.0, 3.0),
                                        map::Point(5.0, 3.0)};  // 4 m across the kitchen
  const RunResult r = drive_path(paper(), diffbot(), path, s);
  ASSERT_EQ(r.status, RunStatus::Success) << r.message;
  EXPECT_NEAR(r.driven_length, 4.0, 0.15);  // stops within the goal tolerance
  EXPECT_LT(r.xte_max, 0.02);               // no slip, no drift on a straight line
  EXPECT_LT(r.max_sink, 0.005);             // the wheels do not sink into the floor
  EXPECT_EQ(r.contacts, 0);
  EXPECT_GT(r.time_to_goal, 4.0 / TrackerSettings::kDefaultMaxSpeed);
  EXPECT_LT(r.time_to_goal, 4.0 / TrackerSettings::kDefaultMaxSpeed + 4.0);
}

TEST(Rollout, PathThroughAWallEndsAsCollisionNamingTheWall) {
  RunSettings s;
  s.max_time = 20;
  const std::vector<map::Point> path = {map::Point(3.0, 3.0),
                                        map::Point(9.0, 4.5)};  // kitchen into lobby, no door
  const RunResult r = drive_path(paper(), diffbot(), path, s);
  EXPECT_EQ(r.status, RunStatus::Collision);
  ASSERT_FALSE(r.contact_events.empty());
  EXPECT_EQ(r.contact_events.front().other_geom.rfind("wall_", 0), 0u)
      << r.contact_events.front().other_geom;
  EXPECT_NEAR(r.contact_events.front().x, 5.95, 0.1);  // the kitchen's east wall
  EXPECT_EQ(r.contact_events.front().robot_geom.rfind("robot_", 0), 0u);
}

TEST(Rollout, APathOutThroughAWallAndBackIsDrivenWholeNotPassedAtItsEnd) {
  // Out of the kitchen through its south wall and back to the point where it turned: the
  // robot stands on the goal after 3 m of a 15 m path.
  RunSettings s;
  s.max_time = 40;
  const RunResult r =
      drive_path(paper(), diffbot(),
                 {map::Point(1, 3), map::Point(4, 3), map::Point(4, -3), map::Point(4, 3)}, s);
  EXPECT_EQ(r.status, RunStatus::Collision) << r.message;
  EXPECT_GT(r.driven_length, 3.5);  // it turned south and drove into the wall
}

TEST(Rollout, APathThatOverlapsItselfIsDrivenToItsEnd) {
  // 1,3 -> 5,3 -> 2,3: the goal lies on the first leg; the run ends after the second.
  RunSettings s;
  s.max_time = 60;
  const RunResult r =
      drive_path(paper(), diffbot(), {map::Point(1, 3), map::Point(5, 3), map::Point(2, 3)}, s);
  ASSERT_EQ(r.status, RunStatus::Success) << r.message;
  EXPECT_GT(r.driven_length, 6.5);
}

TEST(Rollout, AShortReversalIsDrivenNotPassedOver) {
  // 0.5 m out and back in the middle of a straight: the robot stops at each cusp, turns on
  // the spot and drives the reversal.
  RunSettings s;
  s.max_time = 60;
  const RunResult r =
      drive_path(paper(), diffbot(),
                 {map::Point(1, 3), map::Point(3.5, 3), map::Point(3, 3), map::Point(5, 3)}, s);
  ASSERT_EQ(r.status, RunStatus::Success) << r.message;
  // Each cusp is turned at within the goal tolerance of it: 4 m forth, 0.5 m back, less
  // 0.1 m short of either cusp and of the goal.
  EXPECT_GT(r.driven_length, 4.4);
  double back = 0;  // travel westwards
  for (std::size_t k = 1; k < r.trajectory.size(); ++k)
    back += std::max(0.0, r.trajectory[k - 1].x - r.trajectory[k].x);
  EXPECT_GT(back, 0.25);
}

/// A controller that says it is at the goal once the robot is near the goal point, however
/// little of the path it drove: what the rollout's own count must catch.
class GoalPointController : public Controller {
 public:
  void start(const std::vector<map::Point>& path, const ControllerSetup& setup) override {
    path_ = path;
    robot_ = setup.robot;
  }
  WheelCommand update(const ControllerState& st) override {
    const map::Point& g = path_.back();
    const double d = std::hypot(g.x() - st.pose.x, g.y() - st.pose.y);
    if (d < 0.1) return wheel_command(*robot_, 0, 0, true);
    const double err =
        std::remainder(std::atan2(g.y() - st.pose.y, g.x() - st.pose.x) - st.pose.yaw, 2 * M_PI);
    return wheel_command(*robot_, std::abs(err) < 0.3 ? 0.3 : 0.0, 2.0 * err);
  }
  void replace_path(std::vector<map::Point> path) override { path_ = std::move(path); }
  const std::vector<map::Point>& path() const override { return path_; }

 private:
  std::vector<map::Point> path_;
  const RobotModel* robot_ = nullptr;
};

TEST(Rollout, AControllerThatSkipsPartOfThePathEndsPathSkipped) {
  RunSettings s;
  s.max_time = 40;
  GoalPointController cheat;
  const RunResult r =
      drive_path(paper(), diffbot(), {map::Point(1, 3), map::Point(5, 3), map::Point(2, 3)}, s,
                 nullptr, nullptr, &cheat);
  EXPECT_EQ(r.status, RunStatus::PathSkipped);
  EXPECT_NE(r.message.find("not driven"), std::string::npos) << r.message;
  EXPECT_LT(r.driven_length, 1.5);
  EXPECT_EQ(r.time_to_goal, 0.0);
  // The same controller on a path it does drive whole is a Success.
  GoalPointController honest;
  const RunResult ok = drive_path(paper(), diffbot(), {map::Point(1, 3), map::Point(4, 3)}, s,
                                  nullptr, nullptr, &honest);
  EXPECT_EQ(ok.status, RunStatus::Success) << ok.message;
}

// A straight drive through a doorway, from 1.5 m before its opening to 1.5 m after, with the
// given door events.
RunResult drive_through_door(const map::GlobalMap& m, long door,
                             const std::vector<DoorEvent>& doors) {
  const map::DoorwayPassage& d = *m.doorway(door);
  const double ux = d.mouth2.x() - d.mouth1.x(), uy = d.mouth2.y() - d.mouth1.y();
  const double n = std::hypot(ux, uy);
  const std::vector<map::Point> path = {
      map::Point(d.center.x() - 1.5 * ux / n, d.center.y() - 1.5 * uy / n),
      map::Point(d.center.x() + 1.5 * ux / n, d.center.y() + 1.5 * uy / n)};
  RunSettings s;
  s.max_time = 20;
  s.door_events = doors;
  return drive_path(m, diffbot(), path, s);
}

// Doorway 100 (kitchen -> lobby) of the paper map.
RunResult drive_through_door_100(const std::vector<DoorEvent>& doors) {
  return drive_through_door(paper(), 100, doors);
}

TEST(MjcfBuilder, StaticGeomsLieInTilesAndOnlyDoorsThatMoveAreBodies) {
  sgraph::Scene scene = sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml").scene;
  for (sgraph::Doorway& d : scene.doorways)
    if (d.id == 101) d.state = sgraph::DoorState::Closed;
  const map::GlobalMap m = map::GlobalMap::build(scene);
  SceneSettings s;
  s.door_bodies = std::set<long>{100};
  ModelPtr model = load_model_from_xml(build_mjcf(m, s));
  EXPECT_EQ(model->nmocap, 1);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_BODY, "door_100"), 0);
  EXPECT_LT(mj_name2id(model.get(), mjOBJ_BODY, "door_101"), 0);
  const int shut = mj_name2id(model.get(), mjOBJ_GEOM, "door_101");  // shut for good: static
  ASSERT_GE(shut, 0);
  EXPECT_EQ(
      std::string(mj_id2name(model.get(), mjOBJ_BODY, model->geom_bodyid[shut])).rfind("tile_", 0),
      0u);
  EXPECT_LT(mj_name2id(model.get(), mjOBJ_GEOM, "door_102"), 0);  // open for good: nothing
  int walls = 0;
  for (int g = 0; g < model->ngeom; ++g) {
    const char* name = mj_id2name(model.get(), mjOBJ_GEOM, g);
    if (!name || std::string(name).rfind("wall_", 0) != 0) continue;
    ++walls;
    EXPECT_EQ(
        std::string(mj_id2name(model.get(), mjOBJ_BODY, model->geom_bodyid[g])).rfind("tile_", 0),
        0u);
    EXPECT_LE(model->geom_size[3 * g], 4.0 + 0.1) << "cut to half a tile, plus the overlap";
  }
  EXPECT_GT(walls, 20);
  EXPECT_GT(model->nexclude, 0);  // static bodies never meet
  // The static door stops the robot as the door body does.
  const RunResult r = drive_through_door(m, 101, {});
  EXPECT_EQ(r.status, RunStatus::Collision);
  ASSERT_FALSE(r.contact_events.empty());
  EXPECT_EQ(r.contact_events.front().other_geom, "door_101");
}

TEST(Rollout, DoorEvents) {
  const RunResult open = drive_through_door_100({});
  ASSERT_EQ(open.status, RunStatus::Success) << open.message;
  // Closed from the start: the planner's path runs into the door body, named door_100.
  const RunResult shut = drive_through_door_100({{100, 0.0, true}});
  EXPECT_EQ(shut.status, RunStatus::Collision);
  ASSERT_FALSE(shut.contact_events.empty());
  EXPECT_EQ(shut.contact_events.front().other_geom, "door_100");
  // Closed, then open again before the robot gets there: as if it had never closed.
  const RunResult reopened = drive_through_door_100({{100, 0.0, true}, {100, 1.0, false}});
  EXPECT_EQ(reopened.status, RunStatus::Success) << reopened.message;
  EXPECT_EQ(reopened.steps, open.steps);
  // Closing behind the robot once it is through changes nothing either.
  const RunResult behind = drive_through_door_100({{100, open.time_to_goal - 0.5, true}});
  EXPECT_EQ(behind.status, RunStatus::Success) << behind.message;
  EXPECT_EQ(behind.contacts, 0);
  // A door the map does not have is bad input.
  EXPECT_THROW(drive_through_door_100({{999, 1.0, true}}), std::invalid_argument);
  RunSettings bad;
  bad.door_events = {{100, -1.0, true}};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

// Numerical trouble ends a run with a status and a finite state, never a crash or a hang.
bool finite_pose(const RunResult& r) {
  return !r.trajectory.empty() && std::isfinite(r.trajectory.back().x) &&
         std::isfinite(r.trajectory.back().y) && std::isfinite(r.trajectory.back().yaw);
}

TEST(NumericalTrouble, DoorClosingOnTheRobotInItsPassage) {
  // The door body appears where the robot's chassis is: deep penetration at once.
  const RunResult open = drive_through_door_100({});
  ASSERT_EQ(open.status, RunStatus::Success) << open.message;
  const map::DoorwayPassage& d = *paper().doorway(100);
  double t_in = -1;  // when the axle centre is in the opening
  for (std::size_t k = 0; k < open.trajectory.size() && t_in < 0; ++k)
    if (std::hypot(open.trajectory[k].x - d.center.x(), open.trajectory[k].y - d.center.y()) < 0.05)
      t_in = (k + 1) / RunSettings{}.control_rate;
  ASSERT_GT(t_in, 0);
  const RunResult r = drive_through_door_100({{100, t_in, true}});
  EXPECT_TRUE(r.status == RunStatus::Collision || r.status == RunStatus::SimUnstable)
      << to_string(r.status) << ": " << r.message;
  EXPECT_GT(r.contacts, 0);
  EXPECT_TRUE(finite_pose(r));
  EXPECT_LT(r.sim_time, 20.0);  // it ended, by contact or by being stuck, before max_time
}

TEST(NumericalTrouble, RobotDrivenIntoACornerEndsStuckAsACollision) {
  // A path that ends beyond the kitchen's south-west corner: the robot presses into it.
  RunSettings s;
  s.max_time = 60;
  s.stuck_time = 3;
  const RunResult r =
      drive_path(paper(), diffbot(), {map::Point(1.5, 1.5), map::Point(-1.0, -1.0)}, s);
  EXPECT_EQ(r.status, RunStatus::Collision) << r.message;
  EXPECT_TRUE(finite_pose(r));
  EXPECT_LT(r.sim_time, 20.0);  // stuck against the walls well before max_time
  EXPECT_LT(r.max_sink, 0.05);  // not pushed through the floor
}

TEST(NumericalTrouble, TheLargestTimestepAcceptedStillEndsWithAStatus) {
  // 0.05 s, the most SceneSettings accept (beyond it is refused as bad input).
  RunSettings s;
  s.max_time = 20;
  s.scene.timestep = 0.05;
  s.control_rate = 20;
  const RunResult r = drive_path(paper(), diffbot(), {map::Point(1, 3), map::Point(4, 3)}, s);
  // At 0.05 s the diffbot's wheel contacts are too coarse to drive it (Timeout here): an
  // outcome with a finite state and within max_time, never a crash or a hang.
  EXPECT_TRUE(r.status == RunStatus::Timeout || r.status == RunStatus::Stuck ||
              r.status == RunStatus::Success || r.status == RunStatus::SimUnstable)
      << to_string(r.status) << ": " << r.message;
  EXPECT_LE(r.sim_time, s.max_time + 0.05 + 1e-9);
  EXPECT_FALSE(r.message.empty() && r.status != RunStatus::Success);  // says why it ended
  if (r.status != RunStatus::SimUnstable) {
    EXPECT_TRUE(finite_pose(r));
  }
  RunSettings huge = s;
  huge.scene.timestep = 0.5;
  EXPECT_THROW(huge.validate(), std::invalid_argument);
}

TEST(NumericalTrouble, NonFiniteStateIsReportedByMujocoNotPropagated) {
  MujocoWorld world(std::shared_ptr<const mjModel>(
      load_model_from_xml(build_mjcf(paper(), {}, RobotPlacement{&diffbot(), 3, 3, 0})).release(),
      ModelDeleter()));
  take_mujoco_warnings();
  world.data()->qvel[0] = std::nan("");
  world.step();
  const std::vector<std::string> w = take_mujoco_warnings();
  ASSERT_FALSE(w.empty());
  EXPECT_TRUE(std::isfinite(world.data()->qvel[0]));  // MuJoCo reset the state
}

TEST(NumericalTrouble, EveryRunHasAWallClockLimit) {
  RunSettings s;
  s.max_time = 3600;
  s.wall_clock_limit = 0.05;
  const RunResult r = drive_path(paper(), diffbot(), {map::Point(1, 3), map::Point(4, 3)}, s);
  EXPECT_EQ(r.status, RunStatus::Timeout);
  EXPECT_EQ(r.message, "wall-clock limit reached");
  EXPECT_LT(r.wall_seconds, 1.0);
  RunSettings none = s;
  none.wall_clock_limit = std::numeric_limits<double>::infinity();
  EXPECT_THROW(none.validate(), std::invalid_argument);
}

RunResult plan_and_drive(const char* from, const char* to, std::uint32_t seed) {
  const map::GlobalMap& m = paper();
  planner::PlannerSettings ps;
  ps.iterations = 1500;
  ps.seed = seed;
  ps.robot_radius = diffbot().footprint_radius + 0.08;
  planner::SnavPlanner planner(m, ps);
  const planner::Plan plan =
      planner.plan(semantic::resolve_endpoint(from, m), semantic::resolve_endpoint(to, m));
  EXPECT_EQ(plan.status, planner::PlanStatus::Success);
  return drive_path(m, diffbot(), plan.path, RunSettings{});
}

TEST(Rollout, AcrossThePaperMapWithNoContact) {
  const RunResult r = plan_and_drive("kitchen", "lounge", 3);
  ASSERT_EQ(r.status, RunStatus::Success) << r.message;
  EXPECT_EQ(r.contacts, 0);
  EXPECT_GT(r.min_clearance, diffbot().footprint_radius);
  EXPECT_NEAR(r.driven_length, r.planned_length, 0.5);
}

TEST(Rollout, SameSeedSameResult) {
  const RunResult a = plan_and_drive("lab", "office", 5);
  const RunResult b = plan_and_drive("lab", "office", 5);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_DOUBLE_EQ(a.driven_length, b.driven_length);
  EXPECT_DOUBLE_EQ(a.xte_rms, b.xte_rms);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  EXPECT_DOUBLE_EQ(a.trajectory.back().x, b.trajectory.back().x);
}

TEST(Rollout, NumericalBlowUpEndsAsSimUnstableWithMujocosWarning) {
  // The diffbot without its torque limit, a huge servo gain and explicit Euler at 50 ms:
  // MuJoCo reports bad QACC at once; the run must end with that text, not crash or hang.
  std::ifstream in(test::source_dir() + "/models/diffbot.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t p; (p = urdf.find("<limit")) != std::string::npos;)
    urdf.erase(p, urdf.find("/>", p) + 2 - p);
  const RobotModel wild = import_urdf_text(urdf, "diffbot-unlimited.urdf");
  RunSettings s;
  s.max_time = 5;
  s.control_rate = 20;
  s.scene.timestep = 0.05;
  s.scene.integrator = "Euler";
  s.scene.wheel_kv = 1e9;
  s.scene.wheel_torque = 1e9;
  const RunResult r = drive_path(paper(), wild, {map::Point(1, 3), map::Point(4, 3)}, s);
  EXPECT_EQ(r.status, RunStatus::SimUnstable);
  EXPECT_NE(r.message.find("QACC"), std::string::npos) << r.message;
}

TEST(Rollout, TurtleBot3FixtureDrives) {
  const RobotModel tb3 =
      import_urdf(test::source_dir() + "/models/turtlebot3/turtlebot3_burger.urdf");
  const RunResult r =
      drive_path(paper(), tb3, {map::Point(1.0, 3.0), map::Point(4.0, 3.0)}, RunSettings{});
  ASSERT_EQ(r.status, RunStatus::Success) << r.message;
  EXPECT_NEAR(r.driven_length, 3.0, 0.15);
}

}  // namespace
}  // namespace snav::sim
