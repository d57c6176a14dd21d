// Shortens a path under a given validity with OMPL's PathSimplifier (shortcutting and vertex
// reduction, a fixed number of rounds with a seeded generator: reproducible), then, when
// asked, tightens it (path_tightening.h) under the same motion test.
#pragma once

#include <vector>

#include "snav/geometric/geometric_planner.h"
#include "snav/geometric/path_tightening.h"

namespace snav::geometric {

struct ShortenSettings {
  int rounds = 0;                           // of OMPL's shortcutting and vertex reduction
  const TightenSettings* tighten = nullptr;  // null: OMPL's shortcutting only
  Deadline deadline;                         // the rounds and the tightening stop here
};

/// Returns the shortened path; `path` must be valid in `space`. Never longer than the input.
std::vector<map::Point> shorten_path(const map::GlobalMap& map, const std::vector<map::Point>& path,
                                     const SpaceSpec& space, const ShortenSettings& settings);

/// Whether every point of the polyline, every `step` metres, has exact clearance >= radius
/// in the map (the exact test, independent of the planner's validity).
bool path_is_valid(const map::GlobalMap& map, const std::vector<map::Point>& path, double radius,
                   double step = 0.01);

}  // namespace snav::geometric
