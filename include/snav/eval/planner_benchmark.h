// The paper's evaluation (§4.1): random start/goal pairs in different rooms, each mode on
// the same pairs with the same budget, one query at a time so that each budget is honest
// wall time; every path compared with the exact optimum.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "snav/map/global_map.h"
#include "snav/planner/plan.h"
#include "snav/planner/planner_settings.h"

namespace snav::eval {

struct BenchQuery {
  int index = 0;
  map::Point start, goal;
  sgraph::Id start_room = 0, goal_room = 0;
  std::optional<double> optimum;         // exact shortest length for the robot's radius
  std::vector<map::Point> optimum_path;  // its polyline (empty without an optimum)
};

struct BenchRow {
  int query = 0;
  planner::Mode mode = planner::Mode::Sps;
  planner::PlanStatus status = planner::PlanStatus::PlanFailed;
  long samples = 0;
  double raw_length = 0, length = 0, seconds = 0;
  std::optional<double> optimum;
  std::size_t route_rooms = 0;
  std::vector<map::Point> path;  // the planned path (empty unless Success)
  std::vector<geometric::ProgressSample> progress;  // the plan's best cost over time
  double ratio() const { return optimum && *optimum > 0 ? length / *optimum : 0.0; }
  bool success() const { return status == planner::PlanStatus::Success; }
};

struct BenchSettings {
  int queries = 1000;
  std::vector<planner::Mode> modes = {planner::Mode::Irrt, planner::Mode::SGraphs, planner::Mode::Sps};
  std::uint32_t seed = 1;         // the queries' generator; each run's planner seed derives from it
  double min_clearance = 0.05;    // extra clearance of the random endpoints beyond the radius
  planner::PlannerSettings planner;  // time budget, planner, radius, ... (mode is overridden)

  void validate() const;  // throws std::invalid_argument
};

struct RandomPair {
  map::Point start, goal;
  sgraph::Id start_room = 0, goal_room = 0;
};

/// `count` random start/goal pairs in different rooms, each point inside its room's contour
/// with at least `clearance` to every wall, reproducible from `seed`.
std::vector<RandomPair> random_pairs(const map::GlobalMap& map, int count, std::uint32_t seed,
                                     double clearance);

/// The benchmark's queries: random_pairs with clearance radius + min_clearance, each with
/// its exact optimum.
std::vector<BenchQuery> make_queries(const map::GlobalMap& map, const BenchSettings& settings);

/// Runs every query in every mode; `on_row` sees each row as soon as it exists (for
/// writing results as they come, and progress).
std::vector<BenchRow> run_benchmark(
    const map::GlobalMap& map, const BenchSettings& settings,
    const std::vector<BenchQuery>& queries,
    const std::function<void(const BenchQuery&, const BenchRow&)>& on_row);

}  // namespace snav::eval
