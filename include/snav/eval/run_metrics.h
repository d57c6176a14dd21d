// The figures the field compares navigation runs by: the BARN Challenge score, smoothness
// (RMS linear and angular jerk), curvature, time to goal and closest approach (the Nav2
// controller benchmark's metrics). Free functions of a run's logged states, testable without
// MuJoCo.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "snav/sim/rollout.h"

namespace snav::eval {

/// The moving average a jerk is measured over, s.
inline constexpr double kJerkWindow = 0.2;

struct RunMetrics {
  std::optional<double> time_to_goal_s;  // Success only
  /// OT: the optimum's length over the run's top speed (none without an optimum).
  std::optional<double> optimal_time_s;
  /// BARN's score, success x OT / clip(AT, 2 OT, 8 OT), and clipped at 4 OT as the
  /// challenge's report_test.py does. 0 for a failed run.
  std::optional<double> barn_score, barn_score_4ot;
  double mean_speed_mps = 0;         // driven length / simulated time
  double linear_jerk_rms = 0;   // m/s^3, of the measured forward speed (rms_jerk)
  double angular_jerk_rms = 0;  // rad/s^3, of the measured turn rate
  double curvature_mean = 0, curvature_max = 0;  // 1/m, |w| / v while rolling
  double closest_approach_m = 0;     // least clearance of the footprint over the run
  double closest_approach_time_s = 0;

  nlohmann::json to_json() const;
  /// Throws std::invalid_argument naming a field of the wrong type.
  static RunMetrics from_json(const nlohmann::json& j);
};

/// BARN's score of a run: 0 unless `success`, else OT / clip(AT, low * OT, 8 OT) with OT
/// `optimal_time` and AT `actual_time` (s). report_test.py clips at 4 OT.
double barn_score(bool success, double optimal_time, double actual_time, double low = 2.0);

/// RMS of the second derivative of `values` sampled every `dt` s: central differences of
/// their centred moving average over `window` s (at least 3 samples). Unsmoothed, the 3 mm/s
/// chatter of a speed measured at 50 Hz alone makes 10 m/s^3. Only where the whole window
/// fits (a window cut short at the ends reads a steady acceleration as jerk): 0 for fewer
/// than 2 window + 3 samples.
double rms_jerk(const std::vector<double>& values, double dt, double window = kJerkWindow);

/// The run's metrics; `optimum_m` the exact shortest length of its query, when known.
RunMetrics run_metrics(const sim::RunResult& run, std::optional<double> optimum_m);

}  // namespace snav::eval
