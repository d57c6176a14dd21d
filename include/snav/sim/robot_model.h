// A robot as read from URDF: a tree of rigid bodies with joints, inertials and collision
// geometry, and what makes it a differential drive. Plain values, metres and radians.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "snav/sim/robot_profile.h"

namespace snav::sim {

struct Pose3 {
  std::array<double, 3> pos{0, 0, 0};
  std::array<double, 4> quat{1, 0, 0, 0};  // w, x, y, z (MuJoCo's order)
};

enum class GeomShape { Box, Cylinder, Sphere };

struct RobotGeom {
  std::string name;
  GeomShape shape = GeomShape::Box;
  std::array<double, 3> size{0, 0, 0};  // box: full sizes; cylinder: radius, length; sphere: radius
  Pose3 origin;                         // in the link frame
  bool wheel = false;                   // touches the floor with traction
};

struct RobotBody {
  std::string link;
  int parent = -1;                      // index into RobotModel::bodies; -1 for the root
  Pose3 origin;                         // link frame in the parent's frame
  std::string joint;                    // "" for a fixed (welded) link
  std::array<double, 3> axis{0, 0, 1};  // joint axis in the link frame
  double mass = 0;
  Pose3 inertial_origin;
  std::array<double, 6> inertia{0, 0, 0, 0, 0, 0};  // ixx iyy izz ixy ixz iyz
  std::vector<RobotGeom> geoms;
};

/// Two sides of driven wheels turning at one speed each: a differential drive (one wheel a
/// side) or a skid steer (two or more a side, `wheels_per_side` in ROS's
/// diff_drive_controller), commanded the same way.
struct DiffDrive {
  std::vector<std::string> left_joints, right_joints;  // front to back
  double wheel_radius = 0;                             // from the wheels' collision cylinders
  double separation = 0;                               // between the two sides' mean contact lines
  /// The separation the wheel speeds are computed with: `separation` for one wheel a side;
  /// a skid steer's wheels slide sideways as it turns, so its sides must differ more for a
  /// turn rate, as if they were further apart (ICR kinematics, Mandow et al. 2007): the
  /// common estimate separation (1 + (wheelbase / separation)^2).
  double turning_separation = 0;
  double wheelbase = 0;           // front to rear wheel of a side (0 for one wheel a side)
  double max_wheel_speed = 0;     // rad/s, from the URDF's limit (0 = none given)
  double max_torque = 0;          // N m, from the URDF's effort limit (0 = none given)
  double axle_x = 0, axle_z = 0;  // axle centre in the root frame (skid steer: the wheels' mean)
};

struct RobotModel {
  std::string name, source;
  std::vector<RobotBody> bodies;  // parents before children; bodies[0] is the root
  DiffDrive drive;
  double footprint_radius = 0;  // smallest disc about the axle centre holding every geom
  std::string scan_link;        // the 2D lidar's frame: a link named *scan*, *lidar* or *laser*
  RobotProfile profile;         // published limits from a file beside the URDF, if any
  std::vector<std::string> warnings;
};

}  // namespace snav::sim
