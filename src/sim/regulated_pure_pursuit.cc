#include <stdexcept>

#include "snav/sim/controller.h"

namespace snav::sim {

WheelCommand wheel_command(const RobotModel& robot, double v, double w, bool at_goal) {
  const auto [left, right] =
      wheel_speeds(v, w, robot.drive.turning_separation, robot.drive.wheel_radius);
  return {left, right, v, w, at_goal};
}

void RegulatedPurePursuit::start(const std::vector<map::Point>& path, const ControllerSetup& s) {
  if (!s.robot) throw std::invalid_argument("RegulatedPurePursuit: the setup names no robot");
  robot_ = s.robot;
  tracker_.emplace(path, s.tracker);
  turn_loop_.emplace(s.turn_loop);
}

WheelCommand RegulatedPurePursuit::update(const ControllerState& st) {
  const VelocityCommand cmd = tracker_->update(st.pose, st.dt, st.clearance);
  // The wheels get the turn rate that makes the measured one follow the tracker's.
  WheelCommand out = wheel_command(*robot_, cmd.v, turn_loop_->update(cmd.w, st.w, st.dt), cmd.at_goal);
  out.w = cmd.w;
  return out;
}

void RegulatedPurePursuit::replace_path(std::vector<map::Point> path) {
  tracker_->replace_path(std::move(path));
}

void RegulatedPurePursuit::realign(const Pose2& pose) { tracker_->realign(pose); }

WheelCommand RegulatedPurePursuit::hold(const ControllerState& st, const WheelCommand& plain) {
  WheelCommand out = wheel_command(*robot_, plain.v, turn_loop_->update(plain.w, st.w, st.dt), plain.at_goal);
  out.w = plain.w;
  return out;
}

const std::vector<map::Point>& RegulatedPurePursuit::path() const { return tracker_->path(); }

}  // namespace snav::sim
