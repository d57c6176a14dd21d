// One physics-in-the-loop run: the robot tracks a planned path in MuJoCo until it reaches
// the goal, collides, times out, gets stuck, or the simulation goes unstable.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "snav/map/global_map.h"
#include "snav/sim/controller.h"
#include "snav/sim/lidar.h"
#include "snav/sim/mjcf_builder.h"
#include "snav/sim/motion_monitor.h"
#include "snav/sim/navigator.h"
#include "snav/sim/path_tracker.h"
#include "snav/sim/robot_model.h"
#include "snav/sim/run_observer.h"
#include "snav/sim/run_status.h"
#include "snav/sim/turn_rate_loop.h"

namespace snav::sim {

/// A doorway's door moving during a run (the planner is not told): the door body of
/// doorway `door` fills its opening (`closed`) or drops below the floor, at simulated `time`,
/// or (when `within` > 0) once the robot's axle centre first comes within `within` metres
/// of the doorway's centre, and not before `time`.
struct DoorEvent {
  long door = 0;
  double time = 0;
  bool closed = true;
  double within = 0;
};

/// A door that moved, and when.
struct DoorChangeLog {
  long door = 0;
  double time = 0;
  bool closed = true;
};

struct RunSettings {
  double max_time = 120;         // simulated seconds
  double control_rate = 50;      // Hz
  double stuck_time = 10;        // s without stuck_distance of progress ends the run as Stuck
  double stuck_distance = 0.05;  // m
  /// Before a run ends Stuck: this many recoveries, each backing off `backoff_distance`
  /// (where the map leaves room behind) and then planning again from the pose (the
  /// navigator's on_stuck) or re-aligning with the path.
  int recoveries = 2;
  double backoff_distance = 0.15;  // m
  double wall_clock_limit = 300;   // s of real time for the whole rollout
  TrackerSettings tracker;
  TurnRateLoopSettings turn_loop;
  MotionSettings motion;  // when a run ends as Slipping or Stalled
  SceneSettings scene;
  std::vector<DoorEvent> door_events;  // applied in time order
  LidarSettings lidar;                 // scans for the navigator (none without one)
  double stop_time = 1.0;  // s simulated with the wheels stopped after a navigator's Stop

  void validate() const;  // throws std::invalid_argument
};

struct ContactEvent {
  double time = 0;
  double x = 0, y = 0;
  std::string robot_geom, other_geom;
};

/// The robot's state at a control step, beside its pose in RunResult::trajectory.
struct StateSample {
  double t = 0;          // simulated s
  double v = 0, w = 0;   // measured forward speed (m/s) and turn rate (rad/s) over the step
  double clearance = 0;  // from the footprint to the map's nearest wall, m (< 0: inside)
};

struct RunResult {
  RunStatus status = RunStatus::PlanFailed;
  std::string message;
  double time_to_goal = 0;  // simulated s (0 unless Success)
  double sim_time = 0;
  double planned_length = 0, driven_length = 0;
  double xte_rms = 0, xte_max = 0;           // cross-track error to the planned path
  double min_clearance = 0;                  // min SDF distance at the axle centre, m
  double footprint_radius = 0;               // the robot's, m (clearance above it means no contact)
  double max_sink = 0;                       // deepest the root went below its start height, m
  MotionFigures motion;                      // measured against commanded, wheel slip
  int contacts = 0;                          // contact onsets with a wall or a door
  int recoveries = 0;                        // recoveries from no progress begun
  std::vector<ContactEvent> contact_events;  // the first few
  std::vector<Pose2> trajectory;             // at the control rate
  std::vector<StateSample> states;           // one per trajectory pose
  double top_speed = 0;                      // the tracking speed limit the run had, m/s
  std::vector<DoorChangeLog> door_log;       // every door that moved, when
  long scans = 0;                            // lidar scans handed to the navigator
  double wall_seconds = 0;                   // real time of the simulation loop
  long steps = 0;
  double real_time_factor() const { return wall_seconds > 0 ? sim_time / wall_seconds : 0; }
};

/// The scene settings a run builds its MJCF with: `settings.scene`, with door bodies for the
/// doors its events move only (when the scene names none itself).
SceneSettings run_scene(const RunSettings& settings);

/// Builds the scene with the robot at the path's start, heading along its first segment,
/// and drives it along `path`. `observer`, when given, sees every control step (it must not
/// change the world: a run with and without one gives the same result). `navigator`, when
/// given, gets a lidar scan at the lidar's rate and may replace the path or stop the robot.
/// A path of one point (a start at its goal) ends Success at once. `controller`, when given,
/// turns the path into wheel speeds instead of RegulatedPurePursuit (it is started here).
RunResult drive_path(const map::GlobalMap& map, const RobotModel& robot,
                     const std::vector<map::Point>& path, const RunSettings& settings,
                     RunObserver* observer = nullptr, Navigator* navigator = nullptr,
                     Controller* controller = nullptr);

}  // namespace snav::sim
