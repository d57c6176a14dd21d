// The final optimisation of a joined path: a deterministic "taut string" over
// the planner's own segment test. Greedy string pulling removes every vertex it can; then
// points are added on the segments at each remaining turn and every vertex is moved towards
// the chord of its neighbours as far as the test allows, coarse to fine, so the path wraps
// the corners it turns at (a doorway's jambs) instead of passing through a doorway's centre.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <vector>

#include "snav/map/geometry.h"

namespace snav::geometric {

/// Whether the straight motion a-b is valid (the planner's own motion test).
using SegmentTest = std::function<bool(const map::Point& a, const map::Point& b)>;

struct TightenSettings {
  int levels = 7;      // relaxation levels; each after the first halves the spacing at the turns
  int sweeps = 30;     // relaxation passes over the vertices per level, at most
  int bisections = 6;  // a vertex's move is halved at most this often before it stays put
  double min_segment = 0.04;  // metres: shorter segments are not split further
  /// Throws std::invalid_argument naming the setting.
  void validate() const;
};

/// Greedy string pulling: from each kept vertex, the furthest later vertex reachable in one
/// valid motion (checked in order). Never longer than `path`; ends are kept.
std::vector<map::Point> string_pull(const std::vector<map::Point>& path, const SegmentTest& clear);

/// When the optimisation must stop (none: it runs its rounds to the end, reproducibly).
using Deadline = std::optional<std::chrono::steady_clock::time_point>;

/// The whole final optimisation; `path` must be valid under `clear`. The result is valid
/// under `clear`, has the same ends and is never longer; past `deadline` it stops between
/// two passes.
std::vector<map::Point> tighten_path(const std::vector<map::Point>& path, const SegmentTest& clear,
                                     const TightenSettings& settings = {},
                                     const Deadline& deadline = std::nullopt);

}  // namespace snav::geometric
