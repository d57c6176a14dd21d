#include "snav/sim/tracking_bound.h"

#include <algorithm>
#include <cmath>

#include "snav/map/global_map.h"
#include "snav/sgraph/grid_building.h"

namespace snav::sim {

namespace {

constexpr double kRoom = 10.0;  // m, clear size of the course's room

/// The course: straights joined by sharp corners, then two U-turns round a point, as a plan
/// wraps round a jamb at `radius`.
std::vector<map::Point> course(double radius) {
  std::vector<map::Point> p = {{2.0, 2.0}, {5.0, 2.0},   // 90 degrees left
                               {5.0, 4.0}, {3.0, 4.0},   // 90 left
                               {4.5, 5.2}, {2.5, 5.2}};  // 141 right, 141 left
  // U-turns as the tightened paths have them: arcs of 2 cm chords.
  const auto arc = [&](double cx, double cy, double from, double to) {
    const int n = std::max(8, static_cast<int>(std::abs(to - from) * radius / 0.02));
    for (int k = 1; k <= n; ++k) {
      const double a = from + (to - from) * k / n;
      p.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a));
    }
  };
  p.emplace_back(2.0, 5.2);
  arc(2.0, 5.2 + radius, -M_PI / 2, -3 * M_PI / 2);  // heading west, turning right to east
  p.emplace_back(5.0, 5.2 + 2 * radius);
  arc(5.0, 5.2 + 3 * radius, -M_PI / 2, M_PI / 2);   // heading east, turning left to west
  p.emplace_back(3.0, 5.2 + 4 * radius);
  return p;
}

}  // namespace

double planning_radius(const RobotModel& robot, double margin) {
  return robot.footprint_radius + margin;
}

TrackingBound measure_tracking_bound(const RobotModel& robot, const RunSettings& settings) {
  sgraph::GridBuildingSpec spec;
  spec.rows = 1;
  spec.cols = 2;  // the generator makes two rooms or more; the course keeps to the first
  spec.room_width = spec.room_depth = kRoom;
  static const map::GlobalMap room = map::GlobalMap::build(sgraph::make_grid_building(spec));
  RunSettings s = settings;
  // The course's own scene, whatever the run's building: `run` and a campaign measure the
  // same bound for one robot.
  s.scene.wall_height = SceneSettings{}.wall_height;
  s.door_events.clear();
  s.scene.door_bodies.emplace();
  s.max_time = 600;
  s.wall_clock_limit = 86400;  // a loaded machine must not change the bound: no wall clock
  TrackingBound b;
  // The course is wider than a narrow robot needs, but within the room for any robot that
  // fits a 0.9 m doorway.
  const double radius = std::min(planning_radius(robot, kDefaultMargin), 0.6);
  const RunResult r = drive_path(room, robot, course(radius), s);
  b.status = r.status;
  if (r.status != RunStatus::Success) return b;
  b.xte_max = r.xte_max;
  b.margin = std::max(kDefaultMargin, r.xte_max + kMarginReserve);
  return b;
}

}  // namespace snav::sim
