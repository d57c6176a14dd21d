// A run's trajectory as files the field's tools read: CSV for plot scripts and notebooks,
// TUM (`timestamp tx ty tz qx qy qz qw`) for evo.
#pragma once

#include <string>

#include "snav/sim/rollout.h"

namespace snav::eval {

enum class TrajectoryFormat { Csv, Tum };

/// "csv" or "tum"; throws std::invalid_argument naming the choices.
TrajectoryFormat parse_trajectory_format(const std::string& name);

/// One line per control step. CSV: a header `t,x,y,yaw,v,omega,clearance` (s, m, rad, m/s,
/// rad/s, m from the footprint to the nearest wall). TUM: the axle centre at z 0, its
/// heading as a unit quaternion about z.
std::string trajectory_text(const sim::RunResult& run, TrajectoryFormat format);

}  // namespace snav::eval
