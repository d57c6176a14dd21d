#include "snav/sim/rollout.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "snav/geometric/geometric_planner.h"
#include "snav/sim/drive_limits.h"
#include "snav/sim/mjcf_names.h"
#include "snav/sim/mujoco_world.h"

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
  std::vector<int> left, right;  // the wheels' actuators, a side at one speed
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
                     RunObserver* observer, Navigator* navigator) {
  s.validate();
  if (path.empty()) throw std::invalid_argument("drive_path: the path is empty");
  // A start at its goal plans a path of one point: the robot is there already, and the
  // tracker's goal test ends the run at once (Success, 0 m driven).
  if (path.size() == 1) return drive_path(map, robot, {path[0], path[0]}, s, observer, navigator);
  RunResult out;
  out.planned_length = geometric::path_length(path);
  out.footprint_radius = robot.footprint_radius;
  const double yaw0 = std::atan2(path[1].y() - path[0].y(), path[1].x() - path[0].x());
  const std::string xml =
      build_mjcf(map, run_scene(s), RobotPlacement{&robot, path[0].x(), path[0].y(), yaw0});
  std::shared_ptr<const mjModel> model(load_model_from_xml(xml).release(), ModelDeleter());
  for (const std::string& w : take_mujoco_warnings()) {
    out.status = RunStatus::SimUnstable;
    out.message = "MuJoCo warned while compiling: " + w;
    return out;
  }
  MujocoWorld world(model);
  const mjModel* m = world.model();
  mjData* d = world.data();
  RobotIds ids;
  ids.root_body = world.id(mjOBJ_BODY, mjcf::robot(robot.bodies.front().link));
  ids.qpos = m->jnt_qposadr[world.id(mjOBJ_JOINT, mjcf::kRobotRoot)];
  for (std::size_t k = 0; k < robot.drive.left_joints.size(); ++k)
    ids.left.push_back(world.id(mjOBJ_ACTUATOR, mjcf::wheel_actuator(mjcf::kLeft, k)));
  for (std::size_t k = 0; k < robot.drive.right_joints.size(); ++k)
    ids.right.push_back(world.id(mjOBJ_ACTUATOR, mjcf::wheel_actuator(mjcf::kRight, k)));
  for (const auto& [joints, dofs] : {std::pair{&robot.drive.left_joints, &ids.left_dof},
                                     std::pair{&robot.drive.right_joints, &ids.right_dof}})
    for (const std::string& j : *joints) {
      const int id = world.id(mjOBJ_JOINT, j);
      if (id < 0) throw SimError("the scene has no wheel joint " + j);
      dofs->push_back(m->jnt_dofadr[id]);
    }
  const auto missing = [](const std::vector<int>& v) {
    return v.empty() || std::find(v.begin(), v.end(), -1) != v.end();
  };
  if (ids.root_body < 0 || missing(ids.left) || missing(ids.right))
    throw SimError("the scene has no robot");

  std::vector<DoorEvent> doors = s.door_events;
  std::stable_sort(doors.begin(), doors.end(),
                   [](const DoorEvent& a, const DoorEvent& b) { return a.time < b.time; });
  for (const DoorEvent& e : doors)
    if (!map.doorway(e.door))
      throw std::invalid_argument("door event: the map has no doorway " + std::to_string(e.door));
  // Door events fire in time order; one waiting for the robot to come near holds back
  // none of the others.
  std::vector<bool> fired(doors.size(), false);
  auto apply_doors = [&](const Pose2& at) {
    for (std::size_t k = 0; k < doors.size(); ++k) {
      const DoorEvent& e = doors[k];
      if (fired[k] || e.time > d->time + 1e-9) continue;
      if (e.within > 0) {
        const map::Point c = map.doorway(e.door)->center;
        if (std::hypot(at.x - c.x(), at.y - c.y()) > e.within) continue;
      }
      fired[k] = true;
      world.set_door(e.door, e.closed, s.scene.wall_height / 2, door_open_z(s.scene));
      out.door_log.push_back({e.door, d->time, e.closed});
    }
  };

  const DriveLimits limits = drive_limits(robot, s.scene);
  PathTracker tracker(path, fit_tracker(robot, limits, s.tracker));
  MotionMonitor motion(s.motion, robot.drive.turning_separation);
  TurnRateLoop turn_loop(s.turn_loop);
  double measured_w = 0;  // over the last control step
  const int substeps =
      std::max(1, static_cast<int>(std::lround(1.0 / (s.control_rate * m->opt.timestep))));
  const double dt = substeps * m->opt.timestep;
  const auto wall0 = std::chrono::steady_clock::now();
  // Contact pairs and when each last touched: a new contact counts once the pair has been
  // apart for 0.25 s (MuJoCo's contacts flicker while two geoms graze).
  std::map<std::pair<int, int>, double> last_touch;
  double xte2 = 0;
  long samples = 0;
  Pose2 last = axle_pose(d, ids, robot), stuck_ref = last;
  const double z0 = d->qpos[ids.qpos + 2];
  double observer_seconds = 0;
  double stuck_since = 0;
  bool backing_off = false;  // a recovery: reversing from backoff_from until backoff_until
  Pose2 backoff_from;
  double backoff_until = 0;
  out.min_clearance = map.sdf().distance(last.x, last.y);
  out.status = RunStatus::Timeout;

  auto check_contacts = [&] {
    for (int c = 0; c < d->ncon; ++c) {
      int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
      const bool r1 = m->body_rootid[m->geom_bodyid[g1]] == ids.root_body;
      const bool r2 = m->body_rootid[m->geom_bodyid[g2]] == ids.root_body;
      if (r1 == r2) continue;
      if (r2) std::swap(g1, g2);
      const char* other = mj_id2name(m, mjOBJ_GEOM, g2);
      if (!mjcf::is_obstacle(other)) continue;
      auto it = last_touch.find({g1, g2});
      const bool fresh = it == last_touch.end() || d->time - it->second > 0.25;
      last_touch[{g1, g2}] = d->time;
      if (fresh) {
        ++out.contacts;
        if (out.contact_events.size() < 20)
          out.contact_events.push_back({d->time, d->contact[c].pos[0], d->contact[c].pos[1],
                                        mj_id2name(m, mjOBJ_GEOM, g1), other});
      }
    }
  };

  const int scan_body = world.id(mjOBJ_BODY, mjcf::robot(robot.scan_link));
  if (navigator && scan_body < 0) throw SimError("the robot has no scan link body");
  const double scan_period = 1.0 / s.lidar.rate;
  double next_scan = 0;
  bool stopping = false;  // a navigator said Stop: wheels at rest until stop_until
  double stop_until = 0;
  RunStatus stop_status = RunStatus::NoRoute;

  // A navigator's decision: a new path for the tracker, or a stop with its status; false
  // for Continue.
  auto follow = [&](NavDecision nd) {
    if (nd.kind == NavDecision::Kind::NewPath) {
      tracker.replace_path(std::move(nd.path));
    } else if (nd.kind == NavDecision::Kind::Stop) {
      stopping = true;
      stop_until = d->time + s.stop_time;
      stop_status = nd.stop_status;
      out.message = nd.message;
    }
    return nd.kind != NavDecision::Kind::Continue;
  };

  while (d->time < s.max_time) {
    const Pose2 pose = axle_pose(d, ids, robot);
    apply_doors(pose);
    if (navigator && !stopping && d->time + 1e-9 >= next_scan && navigator->wants_scan(pose)) {
      next_scan = d->time + scan_period;
      const LidarScan scan = cast_scan(m, d, scan_body, s.lidar);
      ++out.scans;
      follow(navigator->on_scan(scan, pose));
    }
    if (stopping && d->time >= stop_until) {
      out.status = stop_status;
      break;
    }
    if (backing_off && (std::hypot(pose.x - backoff_from.x, pose.y - backoff_from.y) >=
                            s.backoff_distance ||
                        d->time >= backoff_until)) {
      // Backed off: plan again from here (the navigator's choice), or take up the path.
      backing_off = false;
      // At rest and facing the path first: the tracker's speed from before it got stuck
      // would otherwise drive it back to where it was.
      tracker.realign(pose);
      follow(navigator ? navigator->on_stuck(pose, d->time) : NavDecision{});
    }
    VelocityCommand cmd =
        backing_off
            ? VelocityCommand{-kBackoffSpeed, 0, false}
            : tracker.update(pose, dt, map.sdf().distance(pose.x, pose.y) - robot.footprint_radius);
    if (stopping) cmd = VelocityCommand{};  // stop in place, still simulated for contacts
    if (cmd.at_goal && std::abs(cmd.v) < 1e-3 && std::abs(cmd.w) < 1e-3) {
      out.status = RunStatus::Success;
      out.time_to_goal = d->time;
      break;
    }
    const double wheel_w = turn_loop.update(cmd.w, measured_w, dt);
    const auto [wl, wr] =
        wheel_speeds(cmd.v, wheel_w, robot.drive.turning_separation, robot.drive.wheel_radius);
    for (int a : ids.left) d->ctrl[a] = wl;
    for (int a : ids.right) d->ctrl[a] = wr;
    try {
      for (int k = 0; k < substeps; ++k) {
        world.step();
        ++out.steps;
        check_contacts();
      }
    } catch (const SimError& e) {
      out.status = RunStatus::SimUnstable;
      out.message = e.what();
      break;
    }
    const std::vector<std::string> warnings = take_mujoco_warnings();
    if (!warnings.empty()) {
      out.status = RunStatus::SimUnstable;
      out.message = "MuJoCo: " + warnings.front();
      break;
    }
    const Pose2 now = axle_pose(d, ids, robot);
    MotionFault fault = MotionFault::None;
    {
      // Measured over the control step, at the axle centre, against what was commanded.
      const double c = std::cos(last.yaw), sn = std::sin(last.yaw);
      MotionSample ms;
      ms.dt = dt;
      ms.cmd_v = cmd.v;
      ms.cmd_w = cmd.w;
      ms.v = (c * (now.x - last.x) + sn * (now.y - last.y)) / dt;
      ms.w = std::remainder(now.yaw - last.yaw, 2 * M_PI) / dt;
      ms.rim_left = rim_speed(d, ids.left_dof, robot.drive.wheel_radius);
      ms.rim_right = rim_speed(d, ids.right_dof, robot.drive.wheel_radius);
      fault = motion.add(ms);
      measured_w = ms.w;
    }
    out.max_sink = std::max(out.max_sink, z0 - d->qpos[ids.qpos + 2]);
    out.driven_length += std::hypot(now.x - last.x, now.y - last.y);
    last = now;
    out.trajectory.push_back(now);
    // Against the path being tracked now (a replan replaces it).
    const double e = cross_track_error(tracker.path(), map::Point(now.x, now.y));
    xte2 += e * e;
    ++samples;
    out.xte_max = std::max(out.xte_max, e);
    out.min_clearance = std::min(out.min_clearance, map.sdf().distance(now.x, now.y));
    if (fault != MotionFault::None) {
      out.status = fault == MotionFault::Slipping ? RunStatus::Slipping : RunStatus::Stalled;
      out.message = motion.describe(fault);
      break;
    }
    // Only translation counts as progress: a robot spinning on the spot is stuck too.
    if (std::hypot(now.x - stuck_ref.x, now.y - stuck_ref.y) > s.stuck_distance) {
      stuck_ref = now;
      stuck_since = d->time;
    } else if (d->time - stuck_since > s.stuck_time) {
      // Recovery (Nav2's back-up, then a new plan from the pose): backing off only where
      // the map leaves room behind the robot.
      if (out.recoveries < s.recoveries && !backing_off && !stopping) {
        ++out.recoveries;
        const double behind = map.sdf().distance(now.x - std::cos(now.yaw) * s.backoff_distance,
                                                 now.y - std::sin(now.yaw) * s.backoff_distance);
        backing_off = true;
        backoff_from = now;
        backoff_until = behind > robot.footprint_radius + 0.02 ? d->time + kBackoffTime : d->time;
        stuck_ref = now;
        stuck_since = d->time;
      } else {
        out.status = RunStatus::Stuck;
        out.message = "no progress for " + std::to_string(s.stuck_time) + " s" +
                      (out.recoveries ? " after " + std::to_string(out.recoveries) +
                                            " recovery attempt(s)"
                                      : std::string());
        break;
      }
    }
    if (observer) {
      // The observer's time is not the simulation's: it neither counts towards the wall-clock
      // limit nor the real-time factor, so rendering never changes a run's result.
      const auto t_obs = std::chrono::steady_clock::now();
      RunFrame f{d->time,          now,           cmd.v,           motion.speed(),
                 motion.slip(),    "running",     &out.trajectory, &out.contact_events,
                 &tracker.path()};
      observer->on_step(m, d, f);
      observer_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_obs).count();
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() -
            observer_seconds >
        s.wall_clock_limit) {
      out.status = RunStatus::Timeout;
      out.message = "wall-clock limit reached";
      break;
    }
  }
  out.sim_time = d->time;
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() -
      observer_seconds;
  out.xte_rms = samples ? std::sqrt(xte2 / samples) : 0;
  out.motion = motion.figures();
  if (out.contacts > 0 && out.status != RunStatus::SimUnstable) {
    out.status = RunStatus::Collision;
    const ContactEvent& c = out.contact_events.front();
    out.message = "robot geom " + c.robot_geom + " touched " + c.other_geom +
                  " at t = " + std::to_string(c.time) + " s";
  }
  if (out.status == RunStatus::Timeout && out.message.empty()) out.message = "max_time reached";
  if (observer) {
    RunFrame f{d->time,
               axle_pose(d, ids, robot),
               0.0,
               motion.speed(),
               motion.slip(),
               to_string(out.status),
               &out.trajectory,
               &out.contact_events,
               &tracker.path()};
    observer->on_end(m, d, f);
  }
  return out;
}

}  // namespace snav::sim
