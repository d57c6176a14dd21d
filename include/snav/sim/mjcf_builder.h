// Extrudes the global map into an MJCF scene (MuJoCo 2.2.2 has no model-editing API, so
// the scene is generated as text with tinyxml2 and loaded): a wall box along every edge of
// the free space's boundary, outside it, with openings at the doorways; one mocap door
// body per doorway that can fill its opening; floor, lights, materials; room names as geom
// names; and, optionally, the robot from URDF with velocity actuators on its wheels.
#pragma once

#include <optional>
#include <set>
#include <string>

#include "snav/map/global_map.h"
#include "snav/sim/mjcf_names.h"
#include "snav/sim/robot_model.h"

namespace snav::sim {

struct SceneSettings {
  double wall_height = 2.5;     // metres (the scene file's wall_height)
  double wall_thickness = 0.1;  // metres, outside the free space (half a typical 0.2 m wall)
  double timestep = 0.002;      // seconds
  std::string integrator = "implicit";                // implicit, Euler or RK4 (MuJoCo's names)
  static constexpr double kDefaultWheelSpeed = 20.0;  // rad/s, when nothing gives one
  /// The wheels' velocity gain (N m s / rad), torque (N m) and speed limit (rad/s); 0 takes
  /// them from the robot (drive_limits: the URDF's limits, its mass and wheel radius).
  double wheel_kv = 0;
  double wheel_torque = 0;
  double wheel_speed = 0;
  double wheel_friction = 1.2;  // tangential friction of the wheels on the floor
  double body_friction = 0.02;  // every other robot geom (casters slide)
  /// The doorways whose door can move during a run (a mocap body `door_<id>` each); nullopt:
  /// every doorway. The others stay as the scene has them: open, or shut by a static door
  /// geom `door_<id>`. MuJoCo 2.2.2 spends time on every body at every step: a run makes
  /// bodies for the doors its events move only.
  std::optional<std::set<long>> door_bodies;

  void validate() const;  // throws std::invalid_argument
};

struct RobotPlacement {
  const RobotModel* robot = nullptr;
  double x = 0, y = 0, yaw = 0;  // axle centre on the floor, heading
};

/// Where an open door's body waits: below the floor, where nothing collides with it.
double door_open_z(const SceneSettings& s);

// Callers of sim::wheel_actuator keep working.
using mjcf::wheel_actuator;

/// The MJCF document; its names are those of mjcf_names.h. Geom names: `floor`,
/// `room_<id>_<name>` (floor tints, no collision), `wall_<k>`, `door_<id>` (body and geom; a
/// static geom for a shut door without a body), `robot_<link>_col<k>`; bodies `tile_<i>_<j>`
/// (the static geoms of a 16 m square); joint `robot_root`; actuators `wheel_left`,
/// `wheel_right` (a skid steer's further wheels: `wheel_left_2`, ..., front to back; see
/// wheel_actuator).
std::string build_mjcf(const map::GlobalMap& map, const SceneSettings& settings,
                       const std::optional<RobotPlacement>& robot = std::nullopt);

}  // namespace snav::sim
