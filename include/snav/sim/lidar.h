// A simulated 2D lidar: a horizontal fan of MuJoCo rays from the robot's scan link, seeing
// the walls and doors (geom group 0), never the robot itself (group 2) or the floor tints.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace snav::sim {

struct LidarSettings {
  int rays = 180;          // over 360 degrees (2 degrees apart, like a low-cost LDS)
  double range_max = 4.0;  // m; a ray with no return reads range_max
  double range_min = 0.05;
  double rate = 10;  // scans per simulated second

  void validate() const;  // throws std::invalid_argument
};

/// One scan: ray k leaves (x, y) at heading yaw + angle(k) and returns range[k].
struct LidarScan {
  double time = 0;
  double x = 0, y = 0, yaw = 0;  // the sensor in the world
  double angle_min = 0, angle_step = 0;
  std::vector<double> ranges;
  double range_max = 0;
  double angle(std::size_t k) const { return angle_min + angle_step * static_cast<double>(k); }
};

/// Casts the fan from body `body`'s frame (its origin and heading) in `data`'s current state.
/// Throws SimError when MuJoCo raises an error.
LidarScan cast_scan(const mjModel* model, const mjData* data, int body, const LidarSettings& s);

}  // namespace snav::sim
