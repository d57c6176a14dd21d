// A regression suite: cases of scene, robot, start/goal (points, rooms, or random pairs from
// a seed), mode and planner, budget and door events, each with its expected status, metric
// bounds and tolerances against a baseline.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snav/planner/planner_settings.h"
#include "snav/sim/rollout.h"

namespace snav::map {
class GlobalMap;
}

namespace snav::eval {

struct Bound {
  std::optional<double> min, max;
};

/// A baseline comparison passes when |value - baseline| <= abs + rel * |baseline|.
struct Tolerance {
  double abs = 0, rel = 0;
};

struct SuiteCase {
  std::string id;            // unique within the suite
  std::string scene, robot;  // paths, relative to the suite file's folder
  std::string from, to;      // x,y, room id or name
  planner::Mode mode = planner::Mode::Sps;
  std::string planner = "informedrrtstar";
  long iterations = 1500;  // reproducible by default; 0 when the case gives a time budget
  double time_budget = 0;  // s for the whole query (`time:`), instead of iterations
  std::uint32_t seed = 1;
  double max_time = 120;  // simulated seconds
  /// The status the case must end in; nullopt: "Error" (the case raises an error).
  std::optional<sim::RunStatus> expect_status = sim::RunStatus::Success;
  std::vector<long> block;  // doorways blocked on the semantic layer
  /// Doors moved in the simulation only (the planner is not told): at a time, or once the
  /// robot comes within a distance of the doorway.
  std::vector<sim::DoorEvent> doors;
  bool replan = true;  // the robot watches doorways with its lidar and replans
  /// A path file (CSV, JSON or a Nav2 Path echo) driven instead of an S-Nav plan; its
  /// ends are the query's when `from`/`to` are not given. Resolved like `scene`.
  std::string path;
  /// Writes the run's trajectory beside the case's media: "" (none), "csv" or "tum".
  std::string trajectory;
  std::map<std::string, Bound> bounds;  // metric (a dotted path into the run JSON) -> bounds
  std::map<std::string, Tolerance> tolerances;  // metric -> tolerance against the baseline
  int line = 0;
};

struct Suite {
  std::string name, file;
  std::vector<SuiteCase> cases;
};

/// The tolerances every case starts from (a suite's `tolerances` add to or replace them).
std::map<std::string, Tolerance> default_tolerances();

/// A suite expands to at most this many cases.
inline constexpr std::size_t kMaxSuiteCases = 100000;

/// What reading a suite may cost, and where the maps of its random cases come from.
struct SuiteOptions {
  /// Refused beyond it, before any case is expanded past it.
  std::size_t max_cases = kMaxSuiteCases;
  /// The map of a (resolved) scene path, for `random` and `random_doors`. Empty: each scene
  /// is loaded and built once per suite read.
  std::function<std::shared_ptr<const map::GlobalMap>(const std::string& scene)> map_of;
};

/// Parses a suite file and expands it: a case with `modes: [...]` becomes one case per mode
/// (id `<id>/<mode>`), one with `random: {count, seed, clearance}` one case per random
/// start/goal pair in different rooms (id `<id>-<k>`), drawn reproducibly from the seed on
/// the case's scene. A case with a `path` is driven once, as it is: `modes` and `random`
/// are refused with it. Throws sgraph::SceneError naming the file, the line and the case.
Suite load_suite(const std::string& path, const SuiteOptions& options = {});
/// Same, from suite text already in memory; `path` names it in messages and its folder is
/// where the cases' scene and robot paths are resolved.
Suite parse_suite(const std::string& text, const std::string& path,
                  const SuiteOptions& options = {});

}  // namespace snav::eval
