// Reads a differential-drive robot from URDF with urdfdom.
#pragma once

#include <string>

#include "snav/sim/robot_model.h"

namespace snav::sim {

/// Links, joints, inertials and collision boxes, cylinders and spheres. The two driven
/// wheels are the continuous joints whose child links have a collision cylinder with its
/// axis along the joint axis, lying across the robot (lateral axis), one each side. Visual
/// meshes are not loaded: collision geometry stands in for them, with a warning.
/// Throws std::invalid_argument naming the file, the element, why and the fix: unparseable
/// URDF (any error urdfdom logs, XML nested over 100 deep), joints that do not form a tree
/// (a cycle, a link with two parent joints), more than 256 links or a tree over 64 deep,
/// collision sizes outside [0.1 mm, 10 m], parts over 10 m from the root, a link's mass
/// outside [0, 1e4] kg or an impossible inertia, a joint axis of length 0, a driven wheel's
/// effort or velocity limit <= 0, not a differential drive, unsupported collision geometry
/// only: the limits keep what it accepts within what MuJoCo compiles and simulates.
/// A profile beside the URDF (robot_profile.h) is read into `profile`.
RobotModel import_urdf(const std::string& path);
/// The same from URDF text; `name` stands for the file in messages.
RobotModel import_urdf_text(const std::string& xml, const std::string& name);

}  // namespace snav::sim
