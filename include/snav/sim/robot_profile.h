// What a robot's URDF does not say about how fast it may go: a small YAML file beside it
// (NAME.profile.yaml for NAME.urdf) with the maker's published limits, e.g. the TurtleBot3
// Burger's 0.22 m/s, which its URDF (no joint limits) cannot give.
#pragma once

#include <string>

namespace snav::sim {

struct RobotProfile {
  std::string source;         // the file read; "" when the robot has none
  double max_speed = 0;       // m/s; 0: not given
  double max_turn_rate = 0;   // rad/s
  double max_accel = 0;       // m/s^2
  double max_turn_accel = 0;  // rad/s^2
};

/// Where the profile of the robot in `urdf` would be: the URDF's name with `.urdf`
/// replaced by `.profile.yaml` (appended when the name has another ending).
std::string profile_path(const std::string& urdf);

/// The profile beside `urdf`, or an empty one when there is no such file. Throws
/// sgraph::SceneError (file, line, key, fix) for an unknown key, a value that is not a
/// positive number, or a file that does not parse.
RobotProfile load_robot_profile(const std::string& urdf);

}  // namespace snav::sim
