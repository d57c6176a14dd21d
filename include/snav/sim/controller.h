// The plug point for what turns a path into wheel speeds (Nav2's controller plugin): each
// control step the rollout hands it the robot's measured state and applies the wheel speeds
// it returns. The default is sim::RegulatedPurePursuit; examples/ has another, and the
// rollout's tests swap one in.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "snav/map/geometry.h"
#include "snav/sim/drive_limits.h"
#include "snav/sim/path_tracker.h"
#include "snav/sim/regulation_functions.h"
#include "snav/sim/robot_model.h"
#include "snav/sim/turn_rate_loop.h"

namespace snav::sim {

/// What a controller knows of the robot before the run: its model, what its wheels allow,
/// the tracker settings fitted to it (speed, acceleration and turn-rate limits) and the
/// control period.
struct ControllerSetup {
  const RobotModel* robot = nullptr;
  DriveLimits limits;
  TrackerSettings tracker;  // fitted to the robot (fit_tracker)
  TurnRateLoopSettings turn_loop;
  double dt = 0.02;  // s between two updates
};

/// The robot as measured at a control step.
struct ControllerState {
  double time = 0;      // simulated s
  double dt = 0;        // s since the last update
  Pose2 pose;           // the axle centre
  double v = 0, w = 0;  // forward speed and turn rate over the last control step
  /// From the footprint to the nearest wall of the map, m (doors closed in the run aside).
  double clearance = std::numeric_limits<double>::infinity();
};

struct WheelCommand {
  double left = 0, right = 0;  // rad/s, every wheel of a side
  /// The body velocities meant, m/s and rad/s: what the motion monitor holds the measured
  /// motion against (a controller that corrects for slip commands the wheels otherwise).
  double v = 0, w = 0;
  /// The goal is reached: with v and w at rest the run ends Success.
  bool at_goal = false;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Before the first update.
  virtual void start(const std::vector<map::Point>& path, const ControllerSetup& setup) = 0;
  virtual WheelCommand update(const ControllerState& state) = 0;
  /// A navigator's new path (from near the robot to the goal).
  virtual void replace_path(std::vector<map::Point> path) = 0;
  /// After a recovery moved the robot: take up the path again from `pose`.
  virtual void realign(const Pose2& pose) { (void)pose; }
  /// Each control step while the rollout overrides the path (a recovery backing off, a
  /// stop): the wheel speeds for `plain` (its body velocities, as wheel_command makes them);
  /// by default `plain` itself.
  virtual WheelCommand hold(const ControllerState& state, const WheelCommand& plain) {
    (void)state;
    return plain;
  }
  /// The path followed now (cross-track errors and the renderer use it).
  virtual const std::vector<map::Point>& path() const = 0;
};

/// The wheel speeds of body velocities `v`, `w` for `robot`'s drive.
WheelCommand wheel_command(const RobotModel& robot, double v, double w, bool at_goal = false);

/// The harness's own controller: regulated pure pursuit (PathTracker) for the body
/// velocities, the turn-rate loop for the wheels.
class RegulatedPurePursuit : public Controller {
 public:
  void start(const std::vector<map::Point>& path, const ControllerSetup& setup) override;
  WheelCommand update(const ControllerState& state) override;
  void replace_path(std::vector<map::Point> path) override;
  void realign(const Pose2& pose) override;
  /// Through the turn-rate loop, as a tracked command is, so that it holds the turn rate.
  WheelCommand hold(const ControllerState& state, const WheelCommand& plain) override;
  const std::vector<map::Point>& path() const override;

 private:
  const RobotModel* robot_ = nullptr;
  std::optional<PathTracker> tracker_;
  std::optional<TurnRateLoop> turn_loop_;
};

}  // namespace snav::sim
