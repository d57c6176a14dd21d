// The names in the generated MJCF (mjcf_builder) that other code looks up: one place for the
// contract between the scene builder, the rollout, the renderer and the tests.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>

namespace snav::sim::mjcf {

inline constexpr char kModel[] = "snav_scene";
inline constexpr char kWorldBody[] = "world";  // MuJoCo's own name for body 0
inline constexpr char kFloor[] = "floor";      // the floor's geom
inline constexpr char kSun[] = "sun";          // the light
inline constexpr char kGridTexture[] = "grid";

// Materials.
inline constexpr char kFloorMaterial[] = "floor";
inline constexpr char kWallMaterial[] = "wall";
inline constexpr char kDoorMaterial[] = "door";
inline constexpr char kRoomMaterial[] = "room";
inline constexpr char kRobotMaterial[] = "robot";
inline constexpr char kWheelMaterial[] = "wheel";

// Name prefixes.
inline constexpr char kWallPrefix[] = "wall_";    // wall geoms
inline constexpr char kDoorPrefix[] = "door_";    // door bodies and geoms
inline constexpr char kRoomPrefix[] = "room_";    // floor tints
inline constexpr char kTilePrefix[] = "tile_";    // static bodies
inline constexpr char kRobotPrefix[] = "robot_";  // the robot's bodies and geoms
inline constexpr char kWheelPrefix[] = "wheel_";  // the wheels' actuators

/// The robot's free joint.
inline constexpr char kRobotRoot[] = "robot_root";

/// The sides of a drive, as wheel_actuator() takes them.
inline constexpr char kLeft[] = "left";
inline constexpr char kRight[] = "right";

/// Whether `name` (null: no) begins with `prefix`.
inline bool has_prefix(const char* name, const char* prefix) {
  return name && std::strncmp(name, prefix, std::strlen(prefix)) == 0;
}

/// Wall geom `wall_<k>`.
inline std::string wall_geom(int k) { return kWallPrefix + std::to_string(k); }
/// Door `door_<id>` of doorway `id`: the mocap body and its geom, or a static geom alone.
inline std::string door(long id) { return kDoorPrefix + std::to_string(id); }
/// Floor tint `room_<id>_<name>` (`room_<id>` for a room without a name).
inline std::string room_geom(long id, const std::string& name) {
  return kRoomPrefix + std::to_string(id) + (name.empty() ? "" : "_" + name);
}
/// Static body `tile_<i>_<j>`.
inline std::string tile_body(long i, long j) {
  return kTilePrefix + std::to_string(i) + "_" + std::to_string(j);
}
/// The robot's body of URDF link `link`; its geoms are robot(geom name) likewise.
inline std::string robot(const std::string& name) { return kRobotPrefix + name; }

/// The velocity actuator of the k-th driven wheel (front to back) of a side (kLeft, kRight):
/// `wheel_left`, `wheel_left_2`, ...
inline std::string wheel_actuator(const std::string& side, std::size_t k) {
  return kWheelPrefix + side + (k == 0 ? std::string() : "_" + std::to_string(k + 1));
}

/// What the robot counts contacts with: walls and doors.
inline bool is_obstacle(const char* geom) {
  return has_prefix(geom, kWallPrefix) || has_prefix(geom, kDoorPrefix);
}

}  // namespace snav::sim::mjcf
