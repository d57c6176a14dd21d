// An example of the controller plug point (snav::sim::Controller): plain pure pursuit at a
// constant speed, turning on the spot when the path turns away, with none of the regulation
// (curvature, proximity, approach) of the harness's own RegulatedPurePursuit. The second
// controller the harness's tests swap in.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "snav/sim/controller.h"

namespace snav::examples {

class PurePursuitController : public sim::Controller {
 public:
  explicit PurePursuitController(double lookahead = 0.15) : lookahead_(lookahead) {}

  void start(const std::vector<map::Point>& path, const sim::ControllerSetup& setup) override {
    path_ = path;
    setup_ = setup;
    seg_ = 0;
  }

  sim::WheelCommand update(const sim::ControllerState& st) override {
    const sim::RobotModel& robot = *setup_.robot;
    const map::Point& goal = path_.back();
    const double to_goal = std::hypot(goal.x() - st.pose.x, goal.y() - st.pose.y);
    if (to_goal < setup_.tracker.goal_tolerance) return sim::wheel_command(robot, 0, 0, true);
    // The carrot: the first path point at least the lookahead away, past the segment reached.
    while (seg_ + 1 < path_.size() - 1 &&
           std::hypot(path_[seg_ + 1].x() - st.pose.x, path_[seg_ + 1].y() - st.pose.y) < lookahead_)
      ++seg_;
    const map::Point& carrot = to_goal < lookahead_ ? goal : path_[seg_ + 1];
    const double bearing =
        std::remainder(std::atan2(carrot.y() - st.pose.y, carrot.x() - st.pose.x) - st.pose.yaw, 2 * M_PI);
    const double top = setup_.tracker.max_speed, turn = setup_.tracker.max_turn_rate;
    if (std::abs(bearing) > 0.8)  // facing away: turn on the spot
      return sim::wheel_command(robot, 0, std::copysign(0.5 * turn, bearing));
    // Pure pursuit's arc through the carrot: curvature 2 sin(bearing) / distance.
    const double d = std::max(0.05, std::hypot(carrot.x() - st.pose.x, carrot.y() - st.pose.y));
    const double v = std::min(top, 0.8 * top * std::max(0.2, to_goal));
    const double w = std::clamp(v * 2 * std::sin(bearing) / d, -turn, turn);
    return sim::wheel_command(robot, v, w);
  }

  void replace_path(std::vector<map::Point> path) override {
    path_ = std::move(path);
    seg_ = 0;
  }
  const std::vector<map::Point>& path() const override { return path_; }

 private:
  double lookahead_;
  std::vector<map::Point> path_;
  sim::ControllerSetup setup_;
  std::size_t seg_ = 0;
};

}  // namespace snav::examples
