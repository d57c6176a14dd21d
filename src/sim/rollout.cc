#include "snav/sim/rollout.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "snav/geometric/geometric_planner.h"
#include "snav/sim/drive_limits.h"
#include "snav/sim/mjcf_names.h"
#include "snav/sim/mujoco_world.h"
#include "snav/sim/path_progress.h"

namespace snav::sim {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Success:
      return "Success";
    case RunStatus::Collision:
      return "Collision";
    case RunStatus::Timeout:
      return "Timeout";
    case RunStatus::Stuck:
      return "Stuck";
    case RunStatus::Slipping:
      return "Slipping";
    case RunStatus::Stalled:
      return "Stalled";
    case RunStatus::PlanFailed:
      return "PlanFailed";
    case RunStatus::NoRoute:
      return "NoRoute";
    case RunStatus::SimUnstable:
      return "SimUnstable";
    case RunStatus::PathSkipped:
      return "PathSkipped";
  }
  return "?";
}

void RunSettings::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("run setting ") + what);
  };
  need(std::isfinite(max_time) && max_time > 0 && max_time <= 3600,
       "max_time must be in (0, 3600] s");
  need(std::isfinite(control_rate) && control_rate >= 1 && control_rate <= 1000,
       "control_rate must be in [1, 1000] Hz");
  need(stuck_time > 0 && stuck_distance > 0, "stuck_time and stuck_distance must be > 0");
  need(recoveries >= 0 && recoveries <= 100, "recoveries must be in [0, 100]");
  need(std::isfinite(backoff_distance) && backoff_distance >= 0 && backoff_distance <= 2,
       "backoff_distance must be in [0, 2] m");
  need(std::isfinite(wall_clock_limit) && wall_clock_limit > 0 && wall_clock_limit <= 86400,
       "wall_clock_limit must be in (0, 86400] s (every run has one)");
  for (const DoorEvent& e : door_events) {
    need(std::isfinite(e.time) && e.time >= 0, "door event times must be finite and >= 0 s");
    need(std::isfinite(e.within) && e.within >= 0, "door event distances must be >= 0 m");
  }
  need(std::isfinite(stop_time) && stop_time >= 0 && stop_time <= 60,
       "stop_time must be in [0, 60] s");
  lidar.validate();
  tracker.validate();
  motion.validate();
  turn_loop.validate();
  scene.validate();
}

namespace {

struct RobotIds {
  int root_body = -1, qpos = -1;
  std::vector<int> left, right;          // the wheels' actuators, a side at one speed
  std::vector<int> left_dof, right_dof;  // the wheels' joints' velocity addresses
};

/// A side's mean wheel speed at the rim, m/s.
double rim_speed(const mjData* d, const std::vector<int>& dofs, double radius) {
  double sum = 0;
  for (int a : dofs) sum += d->qvel[a];
  return dofs.empty() ? 0.0 : radius * sum / static_cast<double>(dofs.size());
}

Pose2 axle_pose(const mjData* d, const RobotIds& ids, const RobotModel& r) {
  const double* q = d->qpos + ids.qpos;
  const double w = q[3], x = q[4], y = q[5], z = q[6];
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  // The axle centre lies axle_x ahead of the root along the heading.
  return {q[0] + std::cos(yaw) * r.drive.axle_x, q[1] + std::sin(yaw) * r.drive.axle_x, yaw};
}

constexpr double kBackoffSpeed = 0.1;  // m/s, reversing in a recovery
constexpr double kBackoffTime = 3.0;   // s at most
// A goal reached counts as Success only with at most this much of the path left (m, beyond
// a controller's own goal tolerance) and at least this share of the path covered driven:
// a tracker that cuts a corner drives a little less than its path, never half.
constexpr double kGoalPathSlack = 0.5;
constexpr double kMinDrivenShare = 0.5;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// One run, a phase per member function: run() sets up, then takes control steps until a
/// stop test ends the run, then makes the result.
class Rollout {
 public:
  Rollout(const map::GlobalMap& map, const RobotModel& robot, const std::vector<map::Point>& path,
          const RunSettings& s, RunObserver* observer, Navigator* navigator, Controller* controller)
      : map_(map),
        robot_(robot),
        path_(path),
        s_(s),
        observer_(observer),
        navigator_(navigator),
        ctl_(controller ? controller : &own_controller_) {}

  RunResult run();

 private:
  // Set-up.
  bool load_world();  // false: MuJoCo warned while compiling (the result says so)
  void find_robot();
  void schedule_doors();
  void start_tracking();
  void find_scan_body();

  // One control step; false once a stop test has ended the run.
  bool control_step();
  void apply_doors(const Pose2& at);
  void scan(const Pose2& pose);
  void follow(NavDecision nd);
  void end_backoff(const Pose2& pose);
  WheelCommand command(const Pose2& pose);
  void drive_wheels(const WheelCommand& cmd);
  bool simulate();  // false: numerical trouble (SimUnstable)
  void check_contacts();
  MotionFault measure(const WheelCommand& cmd, const Pose2& now);
  void record(const Pose2& now);
  void check_clearance(const Pose2& now);

  // Stop tests: true ends the run with its status.
  bool navigator_stop_due();
  bool reached_goal(const WheelCommand& cmd);
  bool motion_fault(MotionFault fault);
  bool stuck(const Pose2& now);
  bool over_wall_clock();

  // The observer's frames.
  RunFrame frame(const Pose2& pose, double speed, const char* status) const;
  void observe(const Pose2& now, const WheelCommand& cmd);

  RunResult finish();

  const map::GlobalMap& map_;
  const RobotModel& robot_;
  const std::vector<map::Point>& path_;
  const RunSettings& s_;
  RunObserver* const observer_;
  Navigator* const navigator_;
  RegulatedPurePursuit own_controller_;  // used unless the caller gave one
  Controller* const ctl_;
  PathProgress progress_;  // how much of the path was driven, by the rollout's own count
  RunResult out_;

  std::optional<MujocoWorld> world_;
  const mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  RobotIds ids_;

  // Door events, in time order, and which have fired.
  std::vector<DoorEvent> doors_;
  std::vector<bool> fired_;

  std::optional<MotionMonitor> motion_;
  double measured_v_ = 0, measured_w_ = 0;  // over the last control step
  int substeps_ = 1;
  double dt_ = 0;
  std::chrono::steady_clock::time_point wall0_;
  double observer_seconds_ = 0;
  // Contact pairs and when each last touched: a new contact counts once the pair has been
  // apart for 0.25 s (MuJoCo's contacts flicker while two geoms graze).
  std::map<std::pair<int, int>, double> last_touch_;
  double xte2_ = 0;
  long samples_ = 0;
  Pose2 last_, stuck_ref_;
  double z0_ = 0;
  double stuck_since_ = 0;
  bool backing_off_ = false;  // a recovery: reversing from backoff_from_ until backoff_until_
  Pose2 backoff_from_;
  double backoff_until_ = 0;

  int scan_body_ = -1;
  double scan_period_ = 0;
  double next_scan_ = 0;
  bool stopping_ = false;  // a navigator said Stop: wheels at rest until stop_until_
  double stop_until_ = 0;
  RunStatus stop_status_ = RunStatus::NoRoute;
};

RunResult Rollout::run() {
  out_.planned_length = geometric::path_length(path_);
  out_.footprint_radius = robot_.footprint_radius;
  if (!load_world()) return out_;
  find_robot();
  schedule_doors();
  start_tracking();
  find_scan_body();
  while (d_->time < s_.max_time)
    if (!control_step()) break;
  return finish();
}

bool Rollout::load_world() {
  const double yaw0 = std::atan2(path_[1].y() - path_[0].y(), path_[1].x() - path_[0].x());
  const std::string xml =
      build_mjcf(map_, run_scene(s_), RobotPlacement{&robot_, path_[0].x(), path_[0].y(), yaw0});
  std::shared_ptr<const mjModel> model(load_model_from_xml(xml).release(), ModelDeleter());
  for (const std::string& w : take_mujoco_warnings()) {
    out_.status = RunStatus::SimUnstable;
    out_.message = "MuJoCo warned while compiling: " + w;
    return false;
  }
  world_.emplace(model);
  m_ = world_->model();
  d_ = world_->data();
  return true;
}

void Rollout::find_robot() {
  MujocoWorld& world = *world_;
  ids_.root_body = world.id(mjOBJ_BODY, mjcf::robot(robot_.bodies.front().link));
  ids_.qpos = m_->jnt_qposadr[world.id(mjOBJ_JOINT, mjcf::kRobotRoot)];
  for (std::size_t k = 0; k < robot_.drive.left_joints.size(); ++k)
    ids_.left.push_back(world.id(mjOBJ_ACTUATOR, mjcf::wheel_actuator(mjcf::kLeft, k)));
  for (std::size_t k = 0; k < robot_.drive.right_joints.size(); ++k)
    ids_.right.push_back(world.id(mjOBJ_ACTUATOR, mjcf::wheel_actuator(mjcf::kRight, k)));
  for (const auto& [joints, dofs] : {std::pair{&robot_.drive.left_joints, &ids_.left_dof},
                                     std::pair{&robot_.drive.right_joints, &ids_.right_dof}})
    for (const std::string& j : *joints) {
      const int id = world.id(mjOBJ_JOINT, j);
      if (id < 0) throw SimError("the scene has no wheel joint " + j);
      dofs->push_back(m_->jnt_dofadr[id]);
    }
  const auto missing = [](const std::vector<int>& v) {
    return v.empty() || std::find(v.begin(), v.end(), -1) != v.end();
  };
  if (ids_.root_body < 0 || missing(ids_.left) || missing(ids_.right))
    throw SimError("the scene has no robot");
}

void Rollout::schedule_doors() {
  doors_ = s_.door_events;
  std::stable_sort(doors_.begin(), doors_.end(),
                   [](const DoorEvent& a, const DoorEvent& b) { return a.time < b.time; });
  for (const DoorEvent& e : doors_)
    if (!map_.doorway(e.door))
      throw std::invalid_argument("door event: the map has no doorway " + std::to_string(e.door));
  fired_.assign(doors_.size(), false);
}

void Rollout::start_tracking() {
  substeps_ =
      std::max(1, static_cast<int>(std::lround(1.0 / (s_.control_rate * m_->opt.timestep))));
  dt_ = substeps_ * m_->opt.timestep;
  ControllerSetup setup;
  setup.robot = &robot_;
  setup.limits = drive_limits(robot_, s_.scene);
  setup.tracker = fit_tracker(robot_, setup.limits, s_.tracker);
  setup.turn_loop = s_.turn_loop;
  setup.dt = dt_;
  ctl_->start(path_, setup);
  progress_.start(path_);
  out_.top_speed = setup.tracker.max_speed;
  motion_.emplace(s_.motion, robot_.drive.turning_separation);
  wall0_ = std::chrono::steady_clock::now();
  last_ = axle_pose(d_, ids_, robot_);
  stuck_ref_ = last_;
  z0_ = d_->qpos[ids_.qpos + 2];
  out_.min_clearance = map_.sdf().distance(last_.x, last_.y);
  out_.status = RunStatus::Timeout;
}

void Rollout::find_scan_body() {
  scan_body_ = world_->id(mjOBJ_BODY, mjcf::robot(robot_.scan_link));
  if (navigator_ && scan_body_ < 0) throw SimError("the robot has no scan link body");
  scan_period_ = 1.0 / s_.lidar.rate;
}

bool Rollout::control_step() {
  const Pose2 pose = axle_pose(d_, ids_, robot_);
  apply_doors(pose);
  scan(pose);
  if (navigator_stop_due()) return false;
  end_backoff(pose);
  const WheelCommand cmd = command(pose);
  if (reached_goal(cmd)) return false;
  drive_wheels(cmd);
  if (!simulate()) return false;
  const Pose2 now = axle_pose(d_, ids_, robot_);
  const MotionFault fault = measure(cmd, now);
  record(now);
  check_clearance(now);
  if (motion_fault(fault)) return false;
  if (stuck(now)) return false;
  observe(now, cmd);
  return !over_wall_clock();
}

// Door events fire in time order; one waiting for the robot to come near holds back none of
// the others.
void Rollout::apply_doors(const Pose2& at) {
  for (std::size_t k = 0; k < doors_.size(); ++k) {
    const DoorEvent& e = doors_[k];
    if (fired_[k] || e.time > d_->time + 1e-9) continue;
    if (e.within > 0) {
      const map::Point c = map_.doorway(e.door)->center;
      if (std::hypot(at.x - c.x(), at.y - c.y()) > e.within) continue;
    }
    fired_[k] = true;
    world_->set_door(e.door, e.closed, s_.scene.wall_height / 2, door_open_z(s_.scene));
    out_.door_log.push_back({e.door, d_->time, e.closed});
  }
}

void Rollout::scan(const Pose2& pose) {
  if (navigator_ && !stopping_ && d_->time + 1e-9 >= next_scan_ && navigator_->wants_scan(pose)) {
    next_scan_ = d_->time + scan_period_;
    const LidarScan lidar = cast_scan(m_, d_, scan_body_, s_.lidar);
    ++out_.scans;
    follow(navigator_->on_scan(lidar, pose));
  }
}

// A navigator's decision: a new path for the tracker, or a stop with its status.
void Rollout::follow(NavDecision nd) {
  if (nd.kind == NavDecision::Kind::NewPath) {
    progress_.start(nd.path);
    ctl_->replace_path(std::move(nd.path));
  } else if (nd.kind == NavDecision::Kind::Stop) {
    stopping_ = true;
    stop_until_ = d_->time + s_.stop_time;
    stop_status_ = nd.stop_status;
    out_.message = nd.message;
  }
}

bool Rollout::navigator_stop_due() {
  if (!stopping_ || d_->time < stop_until_) return false;
  out_.status = stop_status_;
  return true;
}

void Rollout::end_backoff(const Pose2& pose) {
  if (!backing_off_ ||
      !(std::hypot(pose.x - backoff_from_.x, pose.y - backoff_from_.y) >= s_.backoff_distance ||
        d_->time >= backoff_until_))
    return;
  // Backed off: plan again from here (the navigator's choice), or take up the path.
  backing_off_ = false;
  // At rest and facing the path first: the tracker's speed from before it got stuck would
  // otherwise drive it back to where it was.
  ctl_->realign(pose);
  follow(navigator_ ? navigator_->on_stuck(pose, d_->time) : NavDecision{});
}

WheelCommand Rollout::command(const Pose2& pose) {
  ControllerState st;
  st.time = d_->time;
  st.dt = dt_;
  st.pose = pose;
  st.v = measured_v_;
  st.w = measured_w_;
  st.clearance = map_.sdf().distance(pose.x, pose.y) - robot_.footprint_radius;
  // Stopped in place (still simulated for contacts), or reversing in a recovery: the
  // controller only holds the turn rate.
  const WheelCommand cmd = stopping_      ? ctl_->hold(st, WheelCommand{})
                           : backing_off_ ? ctl_->hold(st, wheel_command(robot_, -kBackoffSpeed, 0))
                                          : ctl_->update(st);
  if (!std::isfinite(cmd.left) || !std::isfinite(cmd.right) || !std::isfinite(cmd.v) ||
      !std::isfinite(cmd.w))
    throw SimError("the controller commanded a wheel speed that is not a number at t = " +
                   std::to_string(d_->time) + " s");
  return cmd;
}

bool Rollout::reached_goal(const WheelCommand& cmd) {
  if (!(cmd.at_goal && std::abs(cmd.v) < 1e-3 && std::abs(cmd.w) < 1e-3)) return false;
  // The controller's word is checked against the rollout's own count of the path driven: a
  // goal reached by leaving out part of the path is no Success.
  const double left = progress_.remaining(), covered = progress_.covered();
  if (left > kGoalPathSlack || out_.driven_length < kMinDrivenShare * covered) {
    out_.status = RunStatus::PathSkipped;
    char m[256];
    std::snprintf(m, sizeof m,
                  "the controller stopped at the goal at t = %.2f s with %.2f m of the path not "
                  "driven (%.2f m driven, %.2f m of path covered)",
                  d_->time, left, out_.driven_length, covered);
    out_.message = m;
    return true;
  }
  out_.status = RunStatus::Success;
  out_.time_to_goal = d_->time;
  return true;
}

void Rollout::drive_wheels(const WheelCommand& cmd) {
  for (int a : ids_.left) d_->ctrl[a] = cmd.left;
  for (int a : ids_.right) d_->ctrl[a] = cmd.right;
}

bool Rollout::simulate() {
  try {
    for (int k = 0; k < substeps_; ++k) {
      world_->step();
      ++out_.steps;
      check_contacts();
    }
  } catch (const SimError& e) {
    out_.status = RunStatus::SimUnstable;
    out_.message = e.what();
    return false;
  }
  const std::vector<std::string> warnings = take_mujoco_warnings();
  if (!warnings.empty()) {
    out_.status = RunStatus::SimUnstable;
    out_.message = "MuJoCo: " + warnings.front();
    return false;
  }
  return true;
}

void Rollout::check_contacts() {
  for (int c = 0; c < d_->ncon; ++c) {
    int g1 = d_->contact[c].geom1, g2 = d_->contact[c].geom2;
    const bool r1 = m_->body_rootid[m_->geom_bodyid[g1]] == ids_.root_body;
    const bool r2 = m_->body_rootid[m_->geom_bodyid[g2]] == ids_.root_body;
    if (r1 == r2) continue;
    if (r2) std::swap(g1, g2);
    const char* other = mj_id2name(m_, mjOBJ_GEOM, g2);
    if (!mjcf::is_obstacle(other)) continue;
    auto it = last_touch_.find({g1, g2});
    const bool fresh = it == last_touch_.end() || d_->time - it->second > 0.25;
    last_touch_[{g1, g2}] = d_->time;
    if (fresh) {
      ++out_.contacts;
      if (out_.contact_events.size() < 20)
        out_.contact_events.push_back({d_->time, d_->contact[c].pos[0], d_->contact[c].pos[1],
                                       mj_id2name(m_, mjOBJ_GEOM, g1), other});
    }
  }
}

// Measured over the control step, at the axle centre, against what was commanded.
MotionFault Rollout::measure(const WheelCommand& cmd, const Pose2& now) {
  const double c = std::cos(last_.yaw), sn = std::sin(last_.yaw);
  MotionSample ms;
  ms.dt = dt_;
  ms.cmd_v = cmd.v;
  ms.cmd_w = cmd.w;
  ms.v = (c * (now.x - last_.x) + sn * (now.y - last_.y)) / dt_;
  ms.w = std::remainder(now.yaw - last_.yaw, 2 * M_PI) / dt_;
  ms.rim_left = rim_speed(d_, ids_.left_dof, robot_.drive.wheel_radius);
  ms.rim_right = rim_speed(d_, ids_.right_dof, robot_.drive.wheel_radius);
  const MotionFault fault = motion_->add(ms);
  measured_v_ = ms.v;
  measured_w_ = ms.w;
  return fault;
}

void Rollout::record(const Pose2& now) {
  out_.max_sink = std::max(out_.max_sink, z0_ - d_->qpos[ids_.qpos + 2]);
  out_.driven_length += std::hypot(now.x - last_.x, now.y - last_.y);
  progress_.update(map::Point(now.x, now.y));
  last_ = now;
  out_.trajectory.push_back(now);
  out_.states.push_back({d_->time, measured_v_, measured_w_,
                         map_.sdf().distance(now.x, now.y) - robot_.footprint_radius});
  // Against the path being tracked now (a replan replaces it).
  const double e = cross_track_error(ctl_->path(), map::Point(now.x, now.y));
  xte2_ += e * e;
  ++samples_;
  out_.xte_max = std::max(out_.xte_max, e);
}

void Rollout::check_clearance(const Pose2& now) {
  out_.min_clearance = std::min(out_.min_clearance, map_.sdf().distance(now.x, now.y));
}

bool Rollout::motion_fault(MotionFault fault) {
  if (fault == MotionFault::None) return false;
  out_.status = fault == MotionFault::Slipping ? RunStatus::Slipping : RunStatus::Stalled;
  out_.message = motion_->describe(fault);
  return true;
}

bool Rollout::stuck(const Pose2& now) {
  // Only translation counts as progress: a robot spinning on the spot is stuck too.
  if (std::hypot(now.x - stuck_ref_.x, now.y - stuck_ref_.y) > s_.stuck_distance) {
    stuck_ref_ = now;
    stuck_since_ = d_->time;
    return false;
  }
  if (!(d_->time - stuck_since_ > s_.stuck_time)) return false;
  // Recovery (Nav2's back-up, then a new plan from the pose): backing off only where the map
  // leaves room behind the robot.
  if (out_.recoveries < s_.recoveries && !backing_off_ && !stopping_) {
    ++out_.recoveries;
    const double behind = map_.sdf().distance(now.x - std::cos(now.yaw) * s_.backoff_distance,
                                              now.y - std::sin(now.yaw) * s_.backoff_distance);
    backing_off_ = true;
    backoff_from_ = now;
    backoff_until_ = behind > robot_.footprint_radius + 0.02 ? d_->time + kBackoffTime : d_->time;
    stuck_ref_ = now;
    stuck_since_ = d_->time;
    return false;
  }
  out_.status = RunStatus::Stuck;
  out_.message =
      "no progress for " + std::to_string(s_.stuck_time) + " s" +
      (out_.recoveries ? " after " + std::to_string(out_.recoveries) + " recovery attempt(s)"
                       : std::string());
  return true;
}

bool Rollout::over_wall_clock() {
  if (!(seconds_since(wall0_) - observer_seconds_ > s_.wall_clock_limit)) return false;
  out_.status = RunStatus::Timeout;
  out_.message = "wall-clock limit reached";
  return true;
}

RunFrame Rollout::frame(const Pose2& pose, double speed, const char* status) const {
  return RunFrame{d_->time,
                  pose,
                  speed,
                  motion_->speed(),
                  motion_->slip(),
                  status,
                  &out_.trajectory,
                  &out_.contact_events,
                  &ctl_->path(),
                  robot_.footprint_radius};
}

void Rollout::observe(const Pose2& now, const WheelCommand& cmd) {
  if (!observer_) return;
  // The observer's time is not the simulation's: it neither counts towards the wall-clock
  // limit nor the real-time factor, so rendering never changes a run's result.
  const auto t_obs = std::chrono::steady_clock::now();
  observer_->on_step(m_, d_, frame(now, cmd.v, "running"));
  observer_seconds_ += seconds_since(t_obs);
}

RunResult Rollout::finish() {
  out_.sim_time = d_->time;
  out_.wall_seconds = seconds_since(wall0_) - observer_seconds_;
  out_.xte_rms = samples_ ? std::sqrt(xte2_ / samples_) : 0;
  out_.motion = motion_->figures();
  if (out_.contacts > 0 && out_.status != RunStatus::SimUnstable) {
    out_.status = RunStatus::Collision;
    const ContactEvent& c = out_.contact_events.front();
    out_.message = "robot geom " + c.robot_geom + " touched " + c.other_geom +
                   " at t = " + std::to_string(c.time) + " s";
  }
  if (out_.status == RunStatus::Timeout && out_.message.empty()) out_.message = "max_time reached";
  if (observer_)
    observer_->on_end(m_, d_, frame(axle_pose(d_, ids_, robot_), 0.0, to_string(out_.status)));
  return std::move(out_);
}

}  // namespace

SceneSettings run_scene(const RunSettings& s) {
  SceneSettings scene = s.scene;
  if (!scene.door_bodies) {
    scene.door_bodies.emplace();
    for (const DoorEvent& e : s.door_events) scene.door_bodies->insert(e.door);
  }
  return scene;
}

RunResult drive_path(const map::GlobalMap& map, const RobotModel& robot,
                     const std::vector<map::Point>& path, const RunSettings& s,
                     RunObserver* observer, Navigator* navigator, Controller* controller) {
  s.validate();
  if (path.empty()) throw std::invalid_argument("drive_path: the path is empty");
  // A start at its goal plans a path of one point: the robot is there already, and the
  // tracker's goal test ends the run at once (Success, 0 m driven).
  if (path.size() == 1)
    return drive_path(map, robot, {path[0], path[0]}, s, observer, navigator, controller);
  for (const map::Point& p : path)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw std::invalid_argument("drive_path: the path has a point that is not a number");
  return Rollout(map, robot, path, s, observer, navigator, controller).run();
}

}  // namespace snav::sim
