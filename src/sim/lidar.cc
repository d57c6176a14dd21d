#include "snav/sim/lidar.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "snav/sim/mujoco_error_guard.h"

namespace snav::sim {

void LidarSettings::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("lidar setting ") + what);
  };
  need(rays >= 8 && rays <= 4096, "rays must be in [8, 4096]");
  need(std::isfinite(range_max) && range_max > 0.1 && range_max <= 100,
       "range_max must be in (0.1, 100] m");
  need(std::isfinite(range_min) && range_min >= 0 && range_min < range_max,
       "range_min must be in [0, range_max)");
  need(std::isfinite(rate) && rate > 0 && rate <= 100, "rate must be in (0, 100] Hz");
}

LidarScan cast_scan(const mjModel* m, const mjData* d, int body, const LidarSettings& s) {
  LidarScan scan;
  scan.time = d->time;
  const mjtNum* p = d->xpos + 3 * body;
  const mjtNum* R = d->xmat + 9 * body;  // row-major: the body's x axis is column 0
  scan.x = p[0];
  scan.y = p[1];
  scan.yaw = std::atan2(R[3], R[0]);
  scan.angle_min = -M_PI;
  scan.angle_step = 2 * M_PI / s.rays;
  scan.range_max = s.range_max;
  scan.ranges.resize(s.rays);
  const mjtByte groups[mjNGROUP] = {1, 0, 0, 0, 0, 0};  // walls and doors only
  for (int k = 0; k < s.rays; ++k) {
    const double a = scan.yaw + scan.angle(k);
    mjtNum origin[3] = {p[0], p[1], p[2]}, dir[3] = {std::cos(a), std::sin(a), 0};
    int geom = -1;
    const mjtNum r = guarded([&] { return mj_ray(m, d, origin, dir, groups, 1, -1, &geom); });
    scan.ranges[k] = (r < 0 || r > s.range_max) ? s.range_max : std::max<double>(r, s.range_min);
  }
  return scan;
}

}  // namespace snav::sim
