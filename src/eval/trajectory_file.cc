#include "snav/eval/trajectory_file.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace snav::eval {

TrajectoryFormat parse_trajectory_format(const std::string& name) {
  if (name == "csv") return TrajectoryFormat::Csv;
  if (name == "tum") return TrajectoryFormat::Tum;
  throw std::invalid_argument("trajectory format '" + name + "': give csv or tum");
}

std::string trajectory_text(const sim::RunResult& run, TrajectoryFormat format) {
  std::string out = format == TrajectoryFormat::Csv ? "t,x,y,yaw,v,omega,clearance\n"
                                                    : "# timestamp tx ty tz qx qy qz qw\n";
  const std::size_t n = std::min(run.trajectory.size(), run.states.size());
  char line[256];
  for (std::size_t k = 0; k < n; ++k) {
    const sim::Pose2& p = run.trajectory[k];
    const sim::StateSample& s = run.states[k];
    if (format == TrajectoryFormat::Csv)
      std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", s.t, p.x, p.y,
                    p.yaw, s.v, s.w, s.clearance);
    else
      std::snprintf(line, sizeof line, "%.4f %.6f %.6f 0 0 0 %.9f %.9f\n", s.t, p.x, p.y,
                    std::sin(p.yaw / 2), std::cos(p.yaw / 2));
    out += line;
  }
  return out;
}

}  // namespace snav::eval
