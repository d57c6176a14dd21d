// The metrics against values worked out by hand: the BARN score's clip, jerk of signals
// whose jerk is known, curvature of a circle, and the closest approach with its time.
#include <gtest/gtest.h>

#include <cmath>

#include "snav/eval/run_metrics.h"

namespace snav::eval {
namespace {

TEST(RunMetrics, BarnScoreClipsTheTimeBetweenItsBounds) {
  EXPECT_DOUBLE_EQ(barn_score(true, 10, 5), 0.5);         // faster than 2 OT: the ceiling
  EXPECT_DOUBLE_EQ(barn_score(true, 10, 40), 0.25);       // between the bounds: OT / AT
  EXPECT_DOUBLE_EQ(barn_score(true, 10, 100), 0.125);     // slower than 8 OT: the floor
  EXPECT_DOUBLE_EQ(barn_score(true, 10, 30, 4.0), 0.25);  // report_test.py's 4 OT
  EXPECT_DOUBLE_EQ(barn_score(false, 10, 30), 0.0);
  EXPECT_DOUBLE_EQ(barn_score(true, 0, 30), 0.0);
}

TEST(RunMetrics, JerkOfARampIsZeroAndOfASineIsItsThirdDerivative) {
  const double dt = 0.02;
  std::vector<double> ramp, sine;
  for (int k = 0; k < 3000; ++k) {
    ramp.push_back(0.5 * k * dt);                 // constant acceleration: no jerk anywhere
    sine.push_back(0.1 * std::sin(2.0 * k * dt));  // a(t) = 0.2 cos, j(t) = -0.4 sin: RMS 0.4/sqrt(2)
  }
  EXPECT_NEAR(rms_jerk(ramp, dt), 0.0, 1e-6);
  // The 0.2 s moving average damps a 2 rad/s sine by sinc(0.2) = 0.993.
  EXPECT_NEAR(rms_jerk(sine, dt), 0.4 / std::sqrt(2.0), 0.01);
  EXPECT_EQ(rms_jerk({1, 2}, dt), 0.0);
  EXPECT_EQ(rms_jerk(sine, 0.0), 0.0);
}

TEST(RunMetrics, ARunsFiguresFromItsStates) {
  sim::RunResult r;
  r.status = sim::RunStatus::Success;
  r.top_speed = 0.5;
  r.footprint_radius = 0.2;
  r.min_clearance = 0.5;  // the axle's SDF over the run, the start included
  for (int k = 0; k < 500; ++k) {
    const double t = 0.02 * (k + 1);
    // On a circle of radius 2 at 0.4 m/s; closest to a wall at t = 5 s.
    r.states.push_back({t, 0.4, 0.2, 0.3 + 0.01 * std::abs(t - 5.0)});
  }
  r.sim_time = r.time_to_goal = 10;
  r.driven_length = 4;
  const RunMetrics m = run_metrics(r, 4.0);
  EXPECT_DOUBLE_EQ(*m.optimal_time_s, 8.0);
  EXPECT_DOUBLE_EQ(*m.barn_score, 8.0 / 16.0);
  EXPECT_DOUBLE_EQ(*m.barn_score_4ot, 8.0 / 32.0);
  EXPECT_NEAR(m.curvature_mean, 0.5, 1e-12);
  EXPECT_NEAR(m.curvature_max, 0.5, 1e-12);
  EXPECT_NEAR(m.linear_jerk_rms, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.closest_approach_m, 0.3);
  EXPECT_DOUBLE_EQ(m.closest_approach_time_s, 5.0);
  EXPECT_DOUBLE_EQ(m.mean_speed_mps, 0.4);
  // A start nearer a wall than any later step: its clearance, at time 0.
  r.min_clearance = 0.45;
  EXPECT_DOUBLE_EQ(run_metrics(r, 4.0).closest_approach_m, 0.25);
  EXPECT_DOUBLE_EQ(run_metrics(r, 4.0).closest_approach_time_s, 0.0);
  // Failed runs score 0; without an optimum there is no OT.
  r.status = sim::RunStatus::Collision;
  EXPECT_DOUBLE_EQ(*run_metrics(r, 4.0).barn_score, 0.0);
  EXPECT_FALSE(run_metrics(r, std::nullopt).barn_score);
  EXPECT_FALSE(run_metrics(r, 4.0).time_to_goal_s);
  // Round trip.
  const RunMetrics back = RunMetrics::from_json(m.to_json());
  EXPECT_EQ(back.to_json(), m.to_json());
  EXPECT_THROW(RunMetrics::from_json(nlohmann::json{{"barn_score", "high"}}), std::invalid_argument);
}

}  // namespace
}  // namespace snav::eval
