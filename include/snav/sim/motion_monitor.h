// Whether the robot moves as it is told: measured speed against commanded, the wheels'
// odometry against the body's motion, and a diagnosis when it cannot follow its commands
// (its wheels spin on the floor, or its motors cannot turn them). Free of MuJoCo: fed one
// sample per control step.
#pragma once

#include <string>

namespace snav::sim {

struct MotionSample {
  double dt = 0;
  double cmd_v = 0, cmd_w = 0;         // commanded body speeds, m/s and rad/s
  double v = 0, w = 0;                 // measured body speeds at the axle centre
  double rim_left = 0, rim_right = 0;  // measured wheel speed times radius, a side's mean, m/s
};

/// A run's motion, summed over its control steps.
struct MotionFigures {
  /// Straight stretches: a steady forward command (within 2% for 0.5 s) with |w| < 0.1 rad/s.
  double straight_time = 0;    // s
  double commanded_speed = 0;  // mean commanded forward speed there, m/s
  double measured_speed = 0;   // mean measured forward speed there, m/s
  double wheel_travel = 0;     // m the wheels' rims rolled (sides' mean, wheel odometry)
  double body_travel = 0;      // m the body moved under them, the same way
  /// 1 - body_travel / wheel_travel: the share of the wheels' rolling that did not move the
  /// robot (0 for pure rolling; a skid steer slides in its turns).
  double wheel_slip() const;
  double speed_ratio() const;  // measured / commanded on straights (0 without any)
};

enum class MotionFault { None, Slipping, Stalled };

struct MotionSettings {
  double window = 2.0;        // s, the smoothing time of the fault test
  double fault_time = 3.0;    // s a fault must last before it ends the run
  double min_command = 0.05;  // m/s of commanded rim speed below which nothing is judged
  /// The robot moving at less than `follow_fraction` of the command is a fault: Stalled when
  /// its wheels turn at less than `stall_fraction` of it, Slipping when they turn.
  double follow_fraction = 0.5;
  double stall_fraction = 0.3;

  void validate() const;  // throws std::invalid_argument
};

class MotionMonitor {
 public:
  /// `separation`: the one the wheel speeds are commanded with (a skid steer's turning one).
  MotionMonitor(const MotionSettings& settings, double separation);

  /// Adds one control step; returns the fault once it has lasted `fault_time`.
  MotionFault add(const MotionSample& s);
  MotionFigures figures() const;
  /// Smoothed (0.3 s) measured forward speed and slip, for an overlay.
  double speed() const { return speed_; }
  double slip() const;
  /// What the fault looks like in numbers ("wheels at 12% of the command ...").
  std::string describe(MotionFault f) const;

 private:
  MotionSettings s_;
  double half_sep_;
  MotionFigures f_;
  double cmd_sum_ = 0, meas_sum_ = 0;  // over straight time
  double steady_v_ = 0, steady_for_ = 0;
  double c_ = 0, o_ = 0, b_ = 0;  // smoothed rim speeds: commanded, odometry, body
  double speed_ = 0, slip_o_ = 0, slip_b_ = 0;
  MotionFault pending_ = MotionFault::None;
  double pending_for_ = 0;
};

const char* to_string(MotionFault f);

}  // namespace snav::sim
