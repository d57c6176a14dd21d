// Reads a differential-drive robot from URDF with urdfdom.
#pragma once

#include <string>

#include "sim/robot_model.h"

namespace snav::sim {

/// Links, joints, inertials and collision boxes, cylinders and spheres. The two driven
/// wheels are the continuous joints whose child links have a collision cylinder with its
/// axis along the joint axis, lying across the robot (lateral axis), one each side. Visual
/// meshes are not loaded: collision geometry stands in for them, with a warning.
/// Throws std::invalid_argument naming the file, the element and why (unparseable URDF, not
/// a differential drive, unsupported collision geometry only).
RobotModel import_urdf(const std::string& path);
/// The same from URDF text; `name` stands for the file in messages.
RobotModel import_urdf_text(const std::string& xml, const std::string& name);

}  // namespace snav::sim
