// Shortens a path under a given validity with OMPL's PathSimplifier (shortcutting and vertex
// reduction, a fixed number of rounds with a seeded generator: reproducible), then, when
// asked, tightens it (path_tightening.h) under the same motion test.
#pragma once

#include <vector>

#include "snav/geometric/geometric_planner.h"
#include "snav/geometric/path_tightening.h"

namespace snav::geometric {

/// Returns the shortened path; `path` must be valid under (`region`, `validity`). Never
/// longer than the input. `tighten` null: OMPL's shortcutting only. Its rounds and the
/// tightening stop at `deadline`. `valid_region` as for make_space.
std::vector<map::Point> shorten_path(const map::GlobalMap& map, const std::vector<map::Point>& path,
                                     const PlanningRegion& region, Validity validity, double radius,
                                     double motion_resolution, int rounds, std::uint32_t seed,
                                     const TightenSettings* tighten = nullptr,
                                     const Deadline& deadline = std::nullopt,
                                     const PlanningRegion* valid_region = nullptr);

/// Whether every point of the polyline, every `step` metres, has exact clearance >= radius
/// in the map (the exact test, independent of the planner's validity).
bool path_is_valid(const map::GlobalMap& map, const std::vector<map::Point>& path, double radius,
                   double step = 0.01);

}  // namespace snav::geometric
