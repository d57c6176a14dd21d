// One geometric planning problem for a disc robot in the plane, solved with OMPL.
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snav/geometric/path_tightening.h"
#include "snav/geometric/planning_region.h"
#include "snav/map/global_map.h"

namespace snav::geometric {

enum class Validity {
  Sdf,    // the map's signed distance field (clearance >= radius + one cell)
  Region  // inside a planning region with exact clearance (room contours)
};

/// A segment the robot's centre may end on: a doorway's opening.
struct GoalOpening {
  map::Point a, b;
};

/// The OMPL space a problem is planned and shortened in: where samples are drawn, what is
/// valid, for which robot radius, how finely motions are checked, and the seed.
struct SpaceSpec {
  const PlanningRegion* region = nullptr;  // sampled in (and, for Region, what is valid)
  Validity validity = Validity::Region;
  double radius = 0.2;              // m
  double motion_resolution = 0.02;  // m between checked states of a motion
  std::uint32_t seed = 1;
  /// Region validity: the contours tested against (null: `region`'s).
  const PlanningRegion* valid_region = nullptr;
};

struct GeometricProblem {
  map::Point start, goal;
  /// When set, the goal is this segment instead of the point `goal` (which then names it in
  /// reports: the doorway's centre). It must be valid all along.
  std::optional<GoalOpening> goal_opening;
  const PlanningRegion* region =
      nullptr;  // where samples are drawn (and, for Region, what is valid)
  Validity validity = Validity::Region;
  /// Region validity: the contours tested against (null: `region`'s). Plain IRRT* samples
  /// the map's box but tests against the whole free space's contours.
  const PlanningRegion* validity_region = nullptr;
  double radius = 0.2;
  std::string planner = "informedrrtstar";
  double time_budget = 0.1;  // seconds of wall time
  long iterations = 0;       // > 0: stop after this many planner iterations instead (reproducible)
  std::uint32_t seed = 1;
  double motion_resolution = 0.02;  // metres between motion validity checks
  bool stop_when_straight = true;   // end early once the path is the straight line (optimal)
  /// Wall-clock safety net, s: an iteration-bounded solve stops here too (then it is no
  /// longer reproducible and says so in `wall_limited`). Never reached in normal use.
  double wall_limit = 60;
  /// An iteration-bounded solve stops here too (a query's wall-clock bound); it says so in
  /// `wall_limited`.
  Deadline deadline;

  SpaceSpec space() const {
    return {region, validity, radius, motion_resolution, seed, validity_region};
  }
};

/// The planner's state at one moment: for best cost over time (OMPL's progress properties).
struct ProgressSample {
  double seconds = 0;  // since the solver was made (in a Plan: since the query began)
  double best_cost = std::numeric_limits<double>::infinity();  // path length; inf: none yet
  long iterations = 0;                                          // planner iterations so far
};

struct GeometricResult {
  bool solved = false;  // an exact solution reaches the goal
  std::vector<map::Point> path;
  double length = 0;
  long samples = 0;  // states created by the samplers
  long validity_checks = 0;
  double seconds = 0;         // wall time spent on it: set-up and every run
  int runs = 0;               // planner runs (a later run continues the earlier one's tree)
  bool straight = false;      // the straight line was valid: solved without sampling
  /// Sampling found no path and the straight approach into the goal opening along its
  /// normal was taken instead (narrow doorways: see GeometricSolver's approach path).
  bool approached = false;
  bool converged = false;     // nothing left to improve: straight, or at the lower bound
  bool wall_limited = false;  // an iteration-bounded solve stopped at a wall-clock bound instead
  /// Every kProgressEvery iterations and at the end of each run; read-only sampling, so an
  /// iteration-bounded solve plans the same path with it.
  std::vector<ProgressSample> progress;
  std::chrono::steady_clock::time_point made;  // when the solver was made: progress's zero
};

/// Planner iterations between two progress samples.
inline constexpr long kProgressEvery = 64;

/// One problem's planner, kept between runs so that a later run improves on an earlier
/// one (the RRT* family and BIT* grow the same tree on). The straight line is tried when it
/// is set up: a problem it solves never samples.
class GeometricSolver {
 public:
  /// Sets the problem up; throws std::invalid_argument for a bad set-up (unknown planner,
  /// missing region). Endpoints without clearance make an unsolvable problem, not an error.
  GeometricSolver(const map::GlobalMap& map, const GeometricProblem& problem);
  ~GeometricSolver();
  GeometricSolver(const GeometricSolver&) = delete;
  GeometricSolver& operator=(const GeometricSolver&) = delete;

  /// Plans on for `seconds` of wall time, or, when the problem has an iteration bound, for
  /// that many iterations (and `seconds` is ignored); stops early once converged, and at
  /// the first solution when `until_solved`. Returns the result so far.
  const GeometricResult& run(double seconds, bool until_solved = false);
  const GeometricResult& result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Sets up and runs once for the problem's budget. Never throws for an unsolved problem
/// (solved = false), only for bad set-up.
GeometricResult solve(const map::GlobalMap& map, const GeometricProblem& problem);

/// Length of a polyline.
double path_length(const std::vector<map::Point>& path);

}  // namespace snav::geometric
