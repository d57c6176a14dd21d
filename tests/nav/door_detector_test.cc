// The lidar door rule, on synthetic scans and on MuJoCo's rays in the paper map.
#include "snav/nav/door_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "snav/sgraph/scene_loader.h"
#include "snav/sim/mjcf_builder.h"
#include "snav/sim/mujoco_world.h"
#include "snav/sim/urdf_importer.h"
#include "test_support.h"

namespace snav::nav {
namespace {

// A doorway across the y axis at x = 0: room 1 on x < 0, room 2 on x > 0, wall 0.2 m deep.
map::DoorwayPassage door_at_origin(double width = 1.0) {
  map::DoorwayPassage d;
  d.id = 7;
  d.width = width;
  d.depth = 0.2;
  d.mouth1 = map::Point(-0.1, 0);
  d.mouth2 = map::Point(0.1, 0);
  d.jamb1a = map::Point(-0.1, -width / 2);
  d.jamb1b = map::Point(-0.1, width / 2);
  d.jamb2a = map::Point(0.1, -width / 2);
  d.jamb2b = map::Point(0.1, width / 2);
  d.center = map::Point(0, 0);
  return d;
}

// A scan from (x, 0) heading +x whose rays all return `range` (or range_max).
sim::LidarScan uniform_scan(double x, double range, int rays = 360) {
  sim::LidarScan s;
  s.x = x;
  s.yaw = 0;
  s.angle_min = -M_PI;
  s.angle_step = 2 * M_PI / rays;
  s.range_max = 4;
  s.ranges.assign(rays, range);
  return s;
}

TEST(RaySegment, DistanceOrMiss) {
  EXPECT_NEAR(ray_segment_distance(0, 0, 1, 0, map::Point(2, -1), map::Point(2, 1)), 2.0, 1e-12);
  EXPECT_LT(ray_segment_distance(0, 0, -1, 0, map::Point(2, -1), map::Point(2, 1)), 0);
  EXPECT_LT(ray_segment_distance(0, 0, 1, 0, map::Point(2, 0.5), map::Point(2, 1)), 0);
  EXPECT_LT(ray_segment_distance(0, 0, 0, 1, map::Point(2, -1), map::Point(2, 1)), 0);  // parallel
}

TEST(DoorDetector, ClosedOpenOccludedAndOutOfRange) {
  const map::DoorwayPassage d = door_at_origin();
  const DetectorSettings s;
  // Returns at the near mouth: closed.
  DoorObservation o = observe_doorway(d, uniform_scan(-2.0, 1.9), s);
  EXPECT_EQ(o.sight, DoorSight::Closed);
  EXPECT_GE(o.considered, s.min_rays);
  EXPECT_EQ(o.hits, o.considered);
  EXPECT_NEAR(o.distance, 1.9, 1e-9);
  // Returns far beyond the far mouth: open.
  o = observe_doorway(d, uniform_scan(-2.0, 3.5), s);
  EXPECT_EQ(o.sight, DoorSight::Open);
  EXPECT_EQ(o.hits, 0);
  // Something in front of the opening: every ray occluded, nothing seen.
  o = observe_doorway(d, uniform_scan(-2.0, 0.8), s);
  EXPECT_EQ(o.sight, DoorSight::Unseen);
  EXPECT_EQ(o.considered, 0);
  // Too far away to look.
  o = observe_doorway(d, uniform_scan(-3.5, 3.4), s);
  EXPECT_EQ(o.sight, DoorSight::Unseen);
  // From the other side the near mouth is mouth2.
  o = observe_doorway(d, uniform_scan(1.5, 1.4), s);
  EXPECT_EQ(o.sight, DoorSight::Closed);
  EXPECT_NEAR(o.distance, 1.4, 1e-9);
}

TEST(DoorDetector, HalfBlockedIsNeitherAndFewRaysAreNotEnough) {
  const map::DoorwayPassage d = door_at_origin();
  sim::LidarScan scan = uniform_scan(-2.0, 3.5);
  // Rays through the lower half of the opening return at the near mouth (a person, a box).
  for (std::size_t k = 0; k < scan.ranges.size(); ++k)
    if (std::sin(scan.angle(k)) < 0) scan.ranges[k] = 1.9;
  EXPECT_EQ(observe_doorway(d, scan, {}).sight, DoorSight::Unseen);
  // A coarse lidar sees too few rays through a narrow opening to say anything.
  DetectorSettings s;
  s.min_rays = 3;
  EXPECT_EQ(observe_doorway(door_at_origin(0.3), uniform_scan(-2.9, 2.8, 90), s).sight,
            DoorSight::Unseen);
}

TEST(DoorDetector, MujocoRaysSeeTheDoorBodyAndNotTheRobot) {
  const map::GlobalMap m = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml").scene);
  const sim::RobotModel robot = sim::import_urdf(test::source_dir() + "/models/diffbot.urdf");
  EXPECT_EQ(robot.scan_link, "base_scan");
  const map::DoorwayPassage& d = *m.doorway(100);
  // The robot 2 m before door 100's mouth on the kitchen side, facing it.
  const double ux = d.mouth2.x() - d.mouth1.x(), uy = d.mouth2.y() - d.mouth1.y();
  const double n = std::hypot(ux, uy);
  const double x = d.mouth1.x() - 2 * ux / n, y = d.mouth1.y() - 2 * uy / n;
  for (bool closed : {false, true}) {
    const std::string xml =
        sim::build_mjcf(m, {}, sim::RobotPlacement{&robot, x, y, std::atan2(uy, ux)});
    std::shared_ptr<const mjModel> model(sim::load_model_from_xml(xml).release(),
                                         sim::ModelDeleter());
    sim::MujocoWorld world(model);
    world.set_door(100, closed, 1.25, sim::door_open_z({}));
    mj_forward(world.model(), world.data());
    const sim::LidarScan scan =
        sim::cast_scan(world.model(), world.data(), world.id(mjOBJ_BODY, "robot_base_scan"), {});
    for (double r : scan.ranges) EXPECT_GT(r, 0.1);  // never the robot's own geoms
    const DoorObservation o = observe_doorway(d, scan, {});
    EXPECT_EQ(o.sight, closed ? DoorSight::Closed : DoorSight::Open)
        << "closed " << closed << ": " << o.hits << "/" << o.considered;
    EXPECT_NEAR(o.distance, 2.0, 0.1);
  }
}

}  // namespace
}  // namespace snav::nav
