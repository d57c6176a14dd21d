#include "snav/nav/door_detector.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace snav::nav {

void DetectorSettings::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("door detector setting ") + what);
  };
  need(std::isfinite(range) && range > 0.2 && range <= 50, "range must be in (0.2, 50] m");
  need(std::isfinite(jamb_margin) && jamb_margin >= 0 && jamb_margin < 0.5,
       "jamb_margin must be in [0, 0.5) m");
  need(std::isfinite(margin) && margin >= 0 && margin < 1, "margin must be in [0, 1) m");
  need(min_rays >= 1, "min_rays must be >= 1");
  need(min_fraction > 0.5 && min_fraction <= 1, "min_fraction must be in (0.5, 1]");
  need(confirm >= 1 && confirm <= 100, "confirm must be in [1, 100] scans");
}

double ray_segment_distance(double ox, double oy, double dx, double dy, const map::Point& a,
                            const map::Point& b) {
  // Solve o + t d = a + u (b - a) for t >= 0, u in [0, 1].
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double den = dx * ey - dy * ex;
  if (std::abs(den) < 1e-12) return -1;
  const double ax = a.x() - ox, ay = a.y() - oy;
  const double t = (ax * ey - ay * ex) / den;
  const double u = (ax * dy - ay * dx) / den;
  return t >= 0 && u >= 0 && u <= 1 ? t : -1;
}

namespace {
/// The mouth a-b shrunk by `m` at both ends.
std::pair<map::Point, map::Point> shrink(const map::Point& a, const map::Point& b, double m) {
  const double len = std::hypot(b.x() - a.x(), b.y() - a.y());
  if (len <= 2 * m) return {a, a};
  const double ux = (b.x() - a.x()) / len, uy = (b.y() - a.y()) / len;
  return {map::Point(a.x() + ux * m, a.y() + uy * m), map::Point(b.x() - ux * m, b.y() - uy * m)};
}
}  // namespace

DoorObservation observe_doorway(const map::DoorwayPassage& door, const sim::LidarScan& scan,
                                const DetectorSettings& s) {
  DoorObservation obs;
  const double d1 = std::hypot(door.mouth1.x() - scan.x, door.mouth1.y() - scan.y);
  const double d2 = std::hypot(door.mouth2.x() - scan.x, door.mouth2.y() - scan.y);
  const bool side1 = d1 <= d2;
  obs.distance = side1 ? d1 : d2;
  if (obs.distance > s.range) return obs;
  const auto near = side1 ? shrink(door.jamb1a, door.jamb1b, s.jamb_margin)
                          : shrink(door.jamb2a, door.jamb2b, s.jamb_margin);
  const auto far = side1 ? shrink(door.jamb2a, door.jamb2b, s.jamb_margin)
                         : shrink(door.jamb1a, door.jamb1b, s.jamb_margin);
  for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
    const double a = scan.yaw + scan.angle(k);
    const double dx = std::cos(a), dy = std::sin(a);
    const double t_near = ray_segment_distance(scan.x, scan.y, dx, dy, near.first, near.second);
    const double t_far = ray_segment_distance(scan.x, scan.y, dx, dy, far.first, far.second);
    if (t_near < 0 || t_far < 0 || t_far > scan.range_max) continue;  // not through the opening
    const double r = scan.ranges[k];
    if (r < t_near - s.margin) continue;  // occluded before the opening
    ++obs.considered;
    if (r < t_far + s.margin) ++obs.hits;
  }
  if (obs.considered >= s.min_rays) {
    if (obs.hits >= s.min_fraction * obs.considered)
      obs.sight = DoorSight::Closed;
    else if (obs.hits <= (1 - s.min_fraction) * obs.considered)
      obs.sight = DoorSight::Open;
  }
  return obs;
}

}  // namespace snav::nav
