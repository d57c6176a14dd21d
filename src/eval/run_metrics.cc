#include "snav/eval/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace snav::eval {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(); }

std::optional<double> number_field(const json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  if (!j[key].is_number())
    throw std::invalid_argument(std::string("`metrics.") + key + "` is not a number");
  return j[key].get<double>();
}

// Below this the robot is turning on the spot or at rest: its curvature is no path's.
constexpr double kRollingSpeed = 0.05;  // m/s, the tracker's least tracking speed

}  // namespace

json RunMetrics::to_json() const {
  return {{"time_to_goal_s", optional_number(time_to_goal_s)},
          {"optimal_time_s", optional_number(optimal_time_s)},
          {"barn_score", optional_number(barn_score)},
          {"barn_score_4ot", optional_number(barn_score_4ot)},
          {"mean_speed_mps", mean_speed_mps},
          {"linear_jerk_rms", linear_jerk_rms},
          {"angular_jerk_rms", angular_jerk_rms},
          {"curvature_mean", curvature_mean},
          {"curvature_max", curvature_max},
          {"closest_approach_m", closest_approach_m},
          {"closest_approach_time_s", closest_approach_time_s}};
}

RunMetrics RunMetrics::from_json(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("`metrics` is not an object");
  RunMetrics m;
  m.time_to_goal_s = number_field(j, "time_to_goal_s");
  m.optimal_time_s = number_field(j, "optimal_time_s");
  m.barn_score = number_field(j, "barn_score");
  m.barn_score_4ot = number_field(j, "barn_score_4ot");
  m.mean_speed_mps = number_field(j, "mean_speed_mps").value_or(0);
  m.linear_jerk_rms = number_field(j, "linear_jerk_rms").value_or(0);
  m.angular_jerk_rms = number_field(j, "angular_jerk_rms").value_or(0);
  m.curvature_mean = number_field(j, "curvature_mean").value_or(0);
  m.curvature_max = number_field(j, "curvature_max").value_or(0);
  m.closest_approach_m = number_field(j, "closest_approach_m").value_or(0);
  m.closest_approach_time_s = number_field(j, "closest_approach_time_s").value_or(0);
  return m;
}

double barn_score(bool success, double optimal_time, double actual_time, double low) {
  if (!success || !(optimal_time > 0) || !std::isfinite(actual_time)) return 0;
  return optimal_time / std::clamp(actual_time, low * optimal_time, 8 * optimal_time);
}

double rms_jerk(const std::vector<double>& values, double dt, double window) {
  if (values.size() < 3 || !(dt > 0)) return 0;
  const double half_steps = std::clamp(window / dt / 2, 1.0, static_cast<double>(values.size()));
  const std::size_t half = static_cast<std::size_t>(std::lround(half_steps));
  // Only where the whole window fits: a window cut short at the run's ends would read a
  // steady acceleration as a jerk of a/(2 dt).
  if (values.size() < 2 * half + 3) return 0;
  // Prefix sums: the moving average of a long run in one pass.
  std::vector<double> prefix(values.size() + 1, 0.0), mean(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) prefix[k + 1] = prefix[k] + values[k];
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::size_t a = k >= half ? k - half : 0, b = std::min(k + half + 1, values.size());
    mean[k] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = half + 1; k + half + 2 <= mean.size(); ++k, ++n) {
    const double j = (mean[k + 1] - 2 * mean[k] + mean[k - 1]) / (dt * dt);
    sum += j * j;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

RunMetrics run_metrics(const sim::RunResult& run, std::optional<double> optimum_m) {
  RunMetrics m;
  const bool success = run.status == sim::RunStatus::Success;
  if (success) m.time_to_goal_s = run.time_to_goal;
  if (optimum_m && run.top_speed > 0) {
    m.optimal_time_s = *optimum_m / run.top_speed;
    m.barn_score = barn_score(success, *m.optimal_time_s, run.time_to_goal, 2.0);
    m.barn_score_4ot = barn_score(success, *m.optimal_time_s, run.time_to_goal, 4.0);
  }
  m.mean_speed_mps = run.sim_time > 0 ? run.driven_length / run.sim_time : 0;
  const std::vector<sim::StateSample>& s = run.states;
  if (s.empty()) {
    m.closest_approach_m = run.min_clearance - run.footprint_radius;
    return m;
  }
  std::vector<double> v(s.size()), w(s.size());
  double curv_sum = 0;
  std::size_t rolling = 0;
  m.closest_approach_m = s.front().clearance;
  m.closest_approach_time_s = s.front().t;
  for (std::size_t k = 0; k < s.size(); ++k) {
    v[k] = s[k].v;
    w[k] = s[k].w;
    if (s[k].v >= kRollingSpeed) {
      const double c = std::abs(s[k].w) / s[k].v;
      curv_sum += c;
      ++rolling;
      m.curvature_max = std::max(m.curvature_max, c);
    }
    if (s[k].clearance < m.closest_approach_m) {
      m.closest_approach_m = s[k].clearance;
      m.closest_approach_time_s = s[k].t;
    }
  }
  // The start pose has no state sample; the run's own minimum includes it.
  if (run.min_clearance - run.footprint_radius < m.closest_approach_m) {
    m.closest_approach_m = run.min_clearance - run.footprint_radius;
    m.closest_approach_time_s = 0;
  }
  m.curvature_mean = rolling ? curv_sum / static_cast<double>(rolling) : 0;
  const double dt = s.size() > 1 ? (s.back().t - s.front().t) / static_cast<double>(s.size() - 1) : 0;
  m.linear_jerk_rms = rms_jerk(v, dt);
  m.angular_jerk_rms = rms_jerk(w, dt);
  return m;
}

}  // namespace snav::eval
