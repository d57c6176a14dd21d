#include "snav/sim/turn_rate_loop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace snav::sim {

void TurnRateLoopSettings::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("turn-rate loop setting ") + what);
  };
  need(std::isfinite(kp) && kp >= 0 && kp <= 10, "kp must be in [0, 10]");
  need(std::isfinite(ki) && ki >= 0 && ki <= 100, "ki must be in [0, 100] 1/s");
  need(std::isfinite(max_boost) && max_boost >= 0 && max_boost <= 10,
       "max_boost must be in [0, 10]");
}

TurnRateLoop::TurnRateLoop(const TurnRateLoopSettings& s) : s_(s) { s_.validate(); }

double TurnRateLoop::update(double commanded, double measured, double dt) {
  const double error = commanded - measured;
  const double bound = s_.max_boost * std::abs(commanded) + 0.2;
  // Anti-windup: the integral holds no more than the correction may use.
  integral_ = s_.ki > 0 ? std::clamp(integral_ + error * dt, -bound / s_.ki, bound / s_.ki) : 0;
  const double correction = std::clamp(s_.kp * error + s_.ki * integral_, -bound, bound);
  return commanded + correction;
}

}  // namespace snav::sim
