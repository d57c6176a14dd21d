#include "snav/map/map_settings.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace snav::map {
namespace {
// std::to_string shows 1e-300 as 0.000000: the value given is shown when six decimals lose it.
std::string shown(double v) {
  const std::string fixed = std::to_string(v);
  if (std::strtod(fixed.c_str(), nullptr) == v) return fixed;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void require(bool ok, const std::string& name, double v, const std::string& range) {
  if (!ok)
    throw std::invalid_argument("map setting " + name + " = " + shown(v) + ": must be " + range);
}
}  // namespace

void MapSettings::validate() const {
  require(std::isfinite(sdf_resolution) && sdf_resolution >= 0.001 && sdf_resolution <= 1.0,
          "sdf_resolution", sdf_resolution, "in [0.001, 1] m");
  require(std::isfinite(sdf_margin) && sdf_margin >= 0 && sdf_margin <= 10, "sdf_margin",
          sdf_margin, "in [0, 10] m");
  require(std::isfinite(overlap_tolerance) && overlap_tolerance >= 0 && overlap_tolerance <= 0.5,
          "overlap_tolerance", overlap_tolerance, "in [0, 0.5] m");
  require(std::isfinite(passage.snap_distance) && passage.snap_distance > 0 &&
              passage.snap_distance <= 5,
          "passage.snap_distance", passage.snap_distance, "in (0, 5] m");
  require(std::isfinite(passage.overlap) && passage.overlap >= 0 && passage.overlap <= 0.2,
          "passage.overlap", passage.overlap, "in [0, 0.2] m");
  require(std::isfinite(passage.end_tolerance) && passage.end_tolerance >= 0 &&
              passage.end_tolerance <= 1,
          "passage.end_tolerance", passage.end_tolerance, "in [0, 1] m");
}

}  // namespace snav::map
