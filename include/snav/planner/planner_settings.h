// Settings of one S-Nav planning run, in one struct, validated loudly.
#pragma once

#include <cstdint>
#include <string>

#include "snav/geometric/geometric_planner.h"
#include "snav/geometric/path_tightening.h"
#include "snav/semantic/semantic_graph.h"

namespace snav::planner {

/// The paper's three cases (§4): plain IRRT*, IRRT* restricted to F_R, and restricted plus
/// the Subproblem Solver.
enum class Mode { Irrt, SGraphs, Sps };
/// How the Subproblem Solver spends its budget.
enum class Schedule {
  Sequential,  // one after another, the budget divided equally (the paper's protocol)
  Parallel     // on a thread pool, each its own OMPL setup; the budget is wall time
};

const char* to_string(Mode m);
const char* to_string(Schedule s);
/// "irrt", "sgraphs", "sps"; throws std::invalid_argument otherwise.
Mode parse_mode(const std::string& s);
Schedule parse_schedule(const std::string& s);
/// "sdf" or "contours" (Validity::Region); throws std::invalid_argument otherwise.
geometric::Validity parse_irrt_validity(const std::string& s);
const char* irrt_validity_name(geometric::Validity v);

/// Most iterations one geometric problem may be given: beyond it a query runs for minutes.
inline constexpr long kMaxIterations = 10'000'000;

struct PlannerSettings {
  Mode mode = Mode::Sps;
  std::string planner = "informedrrtstar";  // any name of geometric::planner_names()
  double time_budget = 0.1;                 // seconds for the whole query
  long iterations = 0;  // > 0: per-problem iteration bound instead (reproducible)
  /// With `iterations`: > 0 bounds the whole query's wall time too, s (`--time` given with
  /// `--iterations`); a query cut short by it is no longer reproducible and says so.
  double wall_limit = 0;
  std::uint32_t seed = 1;
  double robot_radius = 0.2;  // metres, disc robot
  Schedule schedule = Schedule::Sequential;
  /// Sequential schedule: false splits the budget equally up front (the paper's protocol);
  /// true (time-bounded) gives each its fair share of the time left, and one without a path
  /// by then up to half of what is left for its first (SubproblemSolver::solve).
  bool carry_budget = true;
  /// End a geometric problem once its path is the straight line (provably optimal); false
  /// spends every budget to the end, as the paper's fixed-time protocol does.
  bool stop_when_straight = true;
  int threads = 0;  // parallel schedule; 0 = hardware threads
  /// sps: a subproblem ends anywhere on its doorway's opening (and, sequentially, the next
  /// starts where it crossed) instead of at the doorway's centre as the paper has it.
  bool doorway_goals = true;
  /// irrt: the validity test. Region: exact against the contours of every room and open
  /// doorway (the cheapest exact test); Sdf: the map's SDF, motions checked every
  /// motion_resolution (the paper's baseline checker). Sampling is the map's box either way.
  geometric::Validity irrt_validity = geometric::Validity::Region;
  bool shorten = true;     // shorten the joined path across subproblem boundaries
  int shorten_rounds = 5;  // rounds of OMPL shortcutting
  /// The final optimisation after shortcutting (geometric/path_tightening.h): the path is
  /// pulled taut around the corners it turns at, under the mode's own motion test.
  bool tighten = true;
  /// Time-bounded runs: the share of the budget kept for shortening and tightening (the
  /// geometric planners get the rest; the tightening stops when the budget is spent).
  double tighten_share = 0.1;
  geometric::TightenSettings tightening;
  double motion_resolution = 0.02;  // metres between motion validity checks
  semantic::SemanticSettings semantic;

  /// Throws std::invalid_argument naming the setting and its range.
  void validate() const;
};

/// An iteration bound scaled by `effort` in (0, 1]: 0 (time-bounded) stays 0, else >= 1.
long scaled_iterations(long iterations, double effort);

/// The geometric problem these settings pose from `start` to `goal` in `region`.
geometric::GeometricProblem geometric_problem(const PlannerSettings& s, const map::Point& start,
                                              const map::Point& goal,
                                              const geometric::PlanningRegion& region,
                                              geometric::Validity validity, double budget,
                                              std::uint32_t seed);

}  // namespace snav::planner
