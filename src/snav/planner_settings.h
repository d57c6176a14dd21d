// Settings of one S-Nav planning run, in one struct, validated loudly.
#pragma once

#include <cstdint>
#include <string>

#include "geometric/geometric_planner.h"
#include "semantic/semantic_graph.h"

namespace snav::snav {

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

/// Most iterations one geometric problem may be given: beyond it a query runs for minutes.
inline constexpr long kMaxIterations = 10'000'000;

struct PlannerSettings {
  Mode mode = Mode::Sps;
  std::string planner = "informedrrtstar";  // any name of geometric::planner_names()
  double time_budget = 0.1;                 // seconds for the whole query
  long iterations = 0;  // > 0: per-problem iteration bound instead (reproducible)
  std::uint32_t seed = 1;
  double robot_radius = 0.2;  // metres, disc robot
  Schedule schedule = Schedule::Sequential;
  /// Sequential schedule: false splits the budget equally up front (the paper's protocol);
  /// true hands time a subproblem did not need (it converged early) to the ones after it.
  bool carry_budget = true;
  /// End a geometric problem once its path is the straight line (provably optimal); false
  /// spends every budget to the end, as the paper's fixed-time protocol does.
  bool stop_when_straight = true;
  int threads = 0;                  // parallel schedule; 0 = hardware threads
  bool shorten = true;              // shorten the joined path across subproblem boundaries
  int shorten_rounds = 5;           // rounds of OMPL shortcutting
  double motion_resolution = 0.02;  // metres between motion validity checks
  semantic::SemanticSettings semantic;

  /// Throws std::invalid_argument naming the setting and its range.
  void validate() const;
};

/// The geometric problem these settings pose from `start` to `goal` in `region`.
geometric::GeometricProblem geometric_problem(const PlannerSettings& s, const map::Point& start,
                                              const map::Point& goal,
                                              const geometric::PlanningRegion& region,
                                              geometric::Validity validity, double budget,
                                              std::uint32_t seed);

}  // namespace snav::snav
