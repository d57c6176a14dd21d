// The turn rate a robot achieves, fed back into the turn rate its wheels are commanded with.
// A skid steer's wheels slide sideways as it turns, by an amount no kinematic model gets
// right for every floor and load (the ICR estimate of its turning separation is one guess):
// left open-loop, a Jackal-sized base turned at half the commanded rate in a doorway's
// U-turn and drifted 0.12 m wide. A diff drive turns as commanded and the loop stays idle.
#pragma once

namespace snav::sim {

struct TurnRateLoopSettings {
  double kp = 0.5;         // per unit of turn-rate error
  double ki = 4.0;         // 1/s
  double max_boost = 2.0;  // the correction is at most this times |commanded| + 0.2 rad/s

  void validate() const;  // throws std::invalid_argument
};

class TurnRateLoop {
 public:
  explicit TurnRateLoop(const TurnRateLoopSettings& settings);
  /// The turn rate to command the wheels with, for `commanded` (what the tracker wants) when
  /// the robot turned at `measured` over the last control step of `dt` seconds.
  double update(double commanded, double measured, double dt);

 private:
  TurnRateLoopSettings s_;
  double integral_ = 0;
};

}  // namespace snav::sim
