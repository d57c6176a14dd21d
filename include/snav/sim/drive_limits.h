// What a robot's motors and tyres allow, from its URDF and, where the URDF says nothing, from
// its mass and the scene's defaults. Free functions, testable without MuJoCo.
#pragma once

#include "snav/sim/path_tracker.h"
#include "snav/sim/robot_model.h"

namespace snav::sim {

struct SceneSettings;

struct DriveLimits {
  double wheel_torque = 0;   // N m per driven wheel
  double wheel_speed = 0;    // rad/s
  double wheel_gain = 0;     // velocity actuator gain, N m s / rad
  double mass = 0;           // kg, the whole robot
  double top_speed = 0;      // m/s straight ahead, every wheel at wheel_speed
  double top_turn_rate = 0;  // rad/s on the spot (a skid steer's by its turning separation)
  double top_accel = 0;      // m/s^2 the wheels can give the robot before they slip
};

/// Sum of every body's mass, kg.
double total_mass(const RobotModel& robot);

/// The torque at which a driven wheel starts to spin on the floor when the robot's weight
/// rests evenly on its driven wheels: mu m g r / n. More torque than this only makes a wheel
/// spin, so it is what a robot whose URDF gives no effort limit gets (a 1 kg TurtleBot3
/// with 1.5 N m motors spun its wheels at every correction and wandered 0.3 m off its path).
double traction_torque(const RobotModel& robot, double wheel_friction);

/// The velocity gain that gives full torque at a wheel-speed error worth 5 cm/s at the rim:
/// a robot follows its commands as closely as its motors allow, whatever its size (one
/// gain for all made a 6 N m rover answer a 0.1 rad/s error with 0.2 N m).
double wheel_gain(double torque, double wheel_radius);

/// The limits a run's actuators and tracker use. `scene.wheel_torque` / `wheel_speed` /
/// `wheel_kv` replace the derived values when set (> 0).
DriveLimits drive_limits(const RobotModel& robot, const SceneSettings& scene);

/// The tracker settings `wanted` within what the robot can do: its profile's limits where it
/// has a profile, else 90% of what its wheels allow (a wheel at its top speed leaves nothing
/// to steer with; a skid steer's turn rate half of that again) and half its grip for
/// acceleration. `wanted.max_speed` 0 takes the
/// robot's top speed, at most TrackerSettings::kDefaultMaxSpeed; a `max_speed` given above
/// the robot's top speed throws std::invalid_argument naming both (never silently lowered).
TrackerSettings fit_tracker(const RobotModel& robot, const DriveLimits& limits,
                            const TrackerSettings& wanted);

}  // namespace snav::sim
