#include "snav/sim/motion_monitor.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace snav::sim {

namespace {
double ema(double avg, double x, double dt, double tau) {
  const double a = 1 - std::exp(-dt / tau);
  return avg + a * (x - avg);
}
}  // namespace

double MotionFigures::wheel_slip() const {
  return wheel_travel > 1e-6 ? std::max(0.0, 1 - body_travel / wheel_travel) : 0.0;
}

double MotionFigures::speed_ratio() const {
  return commanded_speed > 0 ? measured_speed / commanded_speed : 0.0;
}

void MotionSettings::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("motion setting ") + what);
  };
  need(std::isfinite(window) && window > 0 && window <= 60, "window must be in (0, 60] s");
  need(std::isfinite(fault_time) && fault_time > 0 && fault_time <= 3600,
       "fault_time must be in (0, 3600] s");
  need(std::isfinite(min_command) && min_command > 0, "min_command must be > 0 m/s");
  need(stall_fraction > 0 && stall_fraction < 1, "stall_fraction must be in (0, 1)");
  need(follow_fraction > 0 && follow_fraction < 1, "follow_fraction must be in (0, 1)");
}

MotionMonitor::MotionMonitor(const MotionSettings& s, double separation)
    : s_(s), half_sep_(0.5 * separation) {
  s_.validate();
}

MotionFault MotionMonitor::add(const MotionSample& m) {
  // Each side's rim speed: what was commanded, what the wheels did, and what the body's
  // motion asks of a wheel that rolls without slipping.
  const double cl = m.cmd_v - m.cmd_w * half_sep_, cr = m.cmd_v + m.cmd_w * half_sep_;
  const double bl = m.v - m.w * half_sep_, br = m.v + m.w * half_sep_;
  const double c = 0.5 * (std::abs(cl) + std::abs(cr));
  const double o = 0.5 * (std::abs(m.rim_left) + std::abs(m.rim_right));
  const double b = 0.5 * (std::abs(bl) + std::abs(br));
  f_.wheel_travel += o * m.dt;
  f_.body_travel += b * m.dt;

  // Forward only: a recovery's reversing is no straight stretch of the route.
  if (std::abs(m.cmd_v - steady_v_) <= 0.02 * std::abs(steady_v_) && m.cmd_v > 1e-3) {
    steady_for_ += m.dt;
  } else {
    steady_v_ = m.cmd_v;
    steady_for_ = 0;
  }
  if (steady_for_ >= 0.5 && std::abs(m.cmd_w) < 0.1) {
    f_.straight_time += m.dt;
    cmd_sum_ += m.cmd_v * m.dt;
    meas_sum_ += m.v * m.dt;
  }

  c_ = ema(c_, c, m.dt, s_.window);
  o_ = ema(o_, o, m.dt, s_.window);
  b_ = ema(b_, b, m.dt, s_.window);
  speed_ = ema(speed_, m.v, m.dt, 0.3);
  slip_o_ = ema(slip_o_, o, m.dt, 0.3);
  slip_b_ = ema(slip_b_, b, m.dt, 0.3);

  MotionFault now = MotionFault::None;
  // Judged against the command, not the wheels: a skid steer's wheels slide in every turn
  // (its turn-rate loop spins them faster than any model), yet it moves as it is told.
  if (c_ > s_.min_command && b_ < s_.follow_fraction * c_)
    now = o_ < s_.stall_fraction * c_ ? MotionFault::Stalled : MotionFault::Slipping;
  if (now != pending_) {
    pending_ = now;
    pending_for_ = 0;
  } else {
    pending_for_ += m.dt;
  }
  return pending_ != MotionFault::None && pending_for_ >= s_.fault_time ? pending_
                                                                        : MotionFault::None;
}

MotionFigures MotionMonitor::figures() const {
  MotionFigures f = f_;
  if (f.straight_time > 0) {
    f.commanded_speed = cmd_sum_ / f.straight_time;
    f.measured_speed = meas_sum_ / f.straight_time;
  }
  return f;
}

double MotionMonitor::slip() const {
  return slip_o_ > 1e-3 ? std::max(0.0, 1 - slip_b_ / slip_o_) : 0.0;
}

std::string MotionMonitor::describe(MotionFault f) const {
  char buf[200];
  const double pct_o = c_ > 0 ? 100 * o_ / c_ : 0, pct_b = c_ > 0 ? 100 * b_ / c_ : 0;
  if (f == MotionFault::Stalled)
    std::snprintf(buf, sizeof buf,
                  "for %.1f s the robot moved at %.0f%% and its wheels turned at %.0f%% of the "
                  "commanded %.2f m/s: the motors cannot move it",
                  pending_for_, pct_b, pct_o, c_);
  else if (f == MotionFault::Slipping)
    std::snprintf(buf, sizeof buf,
                  "for %.1f s the robot moved at %.0f%% of the commanded %.2f m/s while its wheels "
                  "turned at %.0f%%: the wheels slip on the floor",
                  pending_for_, pct_b, c_, pct_o);
  else
    buf[0] = '\0';
  return buf;
}

const char* to_string(MotionFault f) {
  switch (f) {
    case MotionFault::None:
      return "None";
    case MotionFault::Slipping:
      return "Slipping";
    case MotionFault::Stalled:
      return "Stalled";
  }
  return "?";
}

}  // namespace snav::sim
