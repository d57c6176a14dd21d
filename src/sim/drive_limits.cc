#include "snav/sim/drive_limits.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "snav/sim/mjcf_builder.h"

namespace snav::sim {

namespace {
constexpr double kGravity = 9.81;
constexpr double kGainSpeedError = 0.05;  // m/s at the rim for full torque
}  // namespace

double total_mass(const RobotModel& robot) {
  double m = 0;
  for (const RobotBody& b : robot.bodies) m += b.mass;
  return m;
}

double traction_torque(const RobotModel& robot, double wheel_friction) {
  const std::size_t n = robot.drive.left_joints.size() + robot.drive.right_joints.size();
  if (n == 0) return 0;
  return wheel_friction * total_mass(robot) * kGravity * robot.drive.wheel_radius /
         static_cast<double>(n);
}

double wheel_gain(double torque, double wheel_radius) {
  return torque * wheel_radius / kGainSpeedError;
}

DriveLimits drive_limits(const RobotModel& robot, const SceneSettings& scene) {
  const DiffDrive& d = robot.drive;
  DriveLimits l;
  l.mass = total_mass(robot);
  l.wheel_torque = scene.wheel_torque > 0  ? scene.wheel_torque
                   : d.max_torque > 0      ? d.max_torque
                                           : traction_torque(robot, scene.wheel_friction);
  l.wheel_speed = scene.wheel_speed > 0 ? scene.wheel_speed
                  : d.max_wheel_speed > 0 ? d.max_wheel_speed
                                          : SceneSettings::kDefaultWheelSpeed;
  l.wheel_gain = scene.wheel_kv > 0 ? scene.wheel_kv : wheel_gain(l.wheel_torque, d.wheel_radius);
  l.top_speed = l.wheel_speed * d.wheel_radius;
  const double sep = d.turning_separation > 0 ? d.turning_separation : d.separation;
  l.top_turn_rate = sep > 0 ? 2 * l.top_speed / sep : 0;
  const std::size_t n = d.left_joints.size() + d.right_joints.size();
  if (l.mass > 0 && d.wheel_radius > 0) {
    const double motor = static_cast<double>(n) * l.wheel_torque / d.wheel_radius;
    const double grip = scene.wheel_friction * l.mass * kGravity;
    l.top_accel = std::min(motor, grip) / l.mass;
  }
  return l;
}

TrackerSettings fit_tracker(const RobotModel& robot, const DriveLimits& limits,
                            const TrackerSettings& wanted) {
  const RobotProfile& p = robot.profile;
  const auto top = [](double given, double derived) { return given > 0 ? given : derived; };
  const double top_speed = top(p.max_speed, 0.9 * limits.top_speed);
  // A skid steer slides more in its turns than its turning separation predicts (by up to
  // twice on a grippy floor, as a Husky-sized base showed): its turn-rate loop needs
  // headroom in the wheel speeds to make up for it.
  const double skid_allowance = robot.drive.wheelbase > 0 ? 0.5 : 1.0;
  const double top_turn = top(p.max_turn_rate, 0.9 * skid_allowance * limits.top_turn_rate);
  const double top_accel = top(p.max_accel, 0.5 * limits.top_accel);
  TrackerSettings t = wanted;
  if (wanted.max_speed > top_speed + 1e-9) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "a tracking speed of %.3g m/s is above robot %s's top speed, ",
                  wanted.max_speed, robot.name.c_str());
    char top_buf[64];
    std::snprintf(top_buf, sizeof top_buf, "%.3g m/s", top_speed);
    throw std::invalid_argument(
        std::string(buf) + top_buf +
        (p.max_speed > 0 ? " (its profile " + p.source + ")"
                         : " (its wheels' speed limit times their radius, less 10% to steer)") +
        " (fix: ask for " + top_buf + " or less, or leave the speed to the robot)");
  }
  if (t.max_speed <= 0) t.max_speed = std::min(TrackerSettings::kDefaultMaxSpeed, top_speed);
  t.min_speed = std::min(t.min_speed, t.max_speed);
  if (top_turn > 0) t.max_turn_rate = std::min(t.max_turn_rate, top_turn);
  if (top_accel > 0) t.max_accel = std::min(t.max_accel, top_accel);
  if (p.max_turn_accel > 0) t.max_turn_accel = std::min(t.max_turn_accel, p.max_turn_accel);
  return t;
}

}  // namespace snav::sim
