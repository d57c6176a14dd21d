// One case's result, as every campaign reader sees it: what was run, how it ended, what the
// robot saw of closed doors, the wall times, and the verdict. One line of results.jsonl is
// to_json() of it; a line is read back with from_json(), which refuses a line of the wrong
// shape. The run's measured figures that no reader of the harness interprets (lengths,
// cross-track errors, motion, the robot, the plan, settings) travel in `figures`, as
// written, for bounds and baselines to name by their dotted paths.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "snav/eval/run_metrics.h"
#include "snav/sim/run_status.h"

namespace snav::eval {

/// The version of the result document: a reader refuses documents of another version.
inline constexpr int kCaseResultSchema = 1;

struct DetectionRecord {
  double time_s = 0;
  long doorway = 0;
  double distance_m = 0;
  int rays = 0, hits = 0;
  bool false_detection = false;        // the door was open when the robot saw it closed
  std::optional<double> latency_s;     // since the door's last closing
};

struct ReplanRecord {
  double time_s = 0;
  long doorway = 0;
  int solved = 0, reused = 0;                // subproblems
  std::string status;                        // the replan's planner::PlanStatus name
  double length_m = 0;
  std::optional<double> scratch_length_m;    // a from-scratch plan's, where one was made
};

struct DoorLogRecord {
  double time_s = 0;
  long doorway = 0;
  bool closed = false;
};

/// What the robot saw and did about closed doors.
struct Perception {
  bool replan = false;  // whether it watched and replanned at all
  long scans = 0;
  std::vector<DetectionRecord> detections;
  int false_detections = 0;
  std::vector<ReplanRecord> replans;
  std::vector<DoorLogRecord> door_log;  // every door that moved, when
};

/// What was driven against the optimum had the closures been known in advance.
struct Detour {
  double driven_m = 0, optimum_with_closures_m = 0, ratio = 0;
};

/// Real times, s: never compared between runs (everything else repeats exactly).
struct WallTimes {
  std::optional<double> planning_s, simulation_s, real_time_factor;
  std::vector<double> replan_s;
  std::optional<std::vector<double>> replan_from_scratch_s;
  /// Planning and simulation: the case's time in a JUnit report (replans happen within the
  /// simulation).
  double total() const;
};

/// A baseline metric compared: the value and the baseline's, as written.
struct MetricDelta {
  std::string metric;
  std::string value, baseline;
  bool ok = true;
  std::string message;  // when not ok: the value, the baseline and the tolerance
};

struct CaseResult {
  int schema_version = kCaseResultSchema;
  std::string case_id;      // "case"
  std::string fingerprint;  // the digest of the case's inputs (eval::CaseFingerprinter)
  /// How the run ended; nullopt: the case raised an error before it ended (written "Error").
  std::optional<sim::RunStatus> status;
  std::string message;
  std::string mode;
  int contacts = 0;
  std::optional<bool> route_existed;  // with the doors shut at the end, was there a way?
  std::optional<Perception> perception;
  std::optional<Detour> detour;
  std::optional<WallTimes> wall;
  std::optional<RunMetrics> metrics;  // of a driven run (none when nothing was driven)
  // The verdict.
  bool pass = false;
  std::string failure;
  std::optional<std::vector<MetricDelta>> baseline;  // compared with a baseline entry
  std::map<std::string, std::string> media;          // kind -> file under report/
  std::optional<std::string> media_error;
  nlohmann::json provenance = nlohmann::json::object();
  /// The run's other figures, keyed as written (see the header comment).
  nlohmann::json figures = nlohmann::json::object();

  /// "Error" for a case that raised an error, else the run status's name.
  std::string status_name() const;
  bool succeeded() const { return status == sim::RunStatus::Success; }
  bool crashed() const { return !status || *status == sim::RunStatus::SimUnstable; }

  nlohmann::json to_json() const;
  /// Throws std::invalid_argument saying what is wrong with the document's shape.
  static CaseResult from_json(const nlohmann::json& j);

 private:
  static CaseResult parse(const nlohmann::json& j);  // after the shape check
};

/// The value at a dotted path of the result document (e.g. `cross_track_error_m.max`), or
/// null when absent: how suites name the metrics their bounds and baselines compare.
std::optional<nlohmann::json> metric_at(const CaseResult& result, const std::string& dotted);

/// The run status named `name` (as sim::to_string writes it), or nullopt for "Error";
/// throws std::invalid_argument for any other name.
std::optional<sim::RunStatus> parse_case_status(const std::string& name);

}  // namespace snav::eval
