#include "snav/nav/replanning_navigator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace snav::nav {

void NavigatorSettings::validate() const {
  detector.validate();
  if (!(replan_effort > 0 && replan_effort <= 1))
    throw std::invalid_argument("navigator setting replan_effort = " +
                                std::to_string(replan_effort) + ": must be in (0, 1]");
}

ReplanningNavigator::ReplanningNavigator(const map::GlobalMap& map, planner::SnavPlanner& planner,
                                         const planner::Plan& initial,
                                         const NavigatorSettings& settings)
    : map_(map), planner_(planner), plan_(initial), s_(settings) {
  s_.validate();
  last_room_ = plan_.start.room;
}

std::vector<sgraph::Id> ReplanningNavigator::doorways_ahead() const {
  const auto& ds = plan_.route.doorways;
  if (room_index_ >= ds.size()) return {};
  return {ds.begin() + static_cast<long>(room_index_), ds.end()};
}

map::Point ReplanningNavigator::plannable(const map::Point& p) const {
  const double need = planner_.settings().robot_radius + 0.01;
  if (map_.wall_distance(p) >= need) return p;
  // Rings of candidates, nearest first: the first with clearance inside the same room.
  for (double r = 0.02; r <= 0.3 + 1e-9; r += 0.02)
    for (int k = 0; k < 32; ++k) {
      const double a = 2 * M_PI * k / 32;
      const map::Point q(p.x() + r * std::cos(a), p.y() + r * std::sin(a));
      if (map_.wall_distance(q) >= need && map_.room_at(q)) return q;
    }
  return p;  // the planner will say PlanFailed
}

bool ReplanningNavigator::wants_scan(const sim::Pose2& pose) {
  track(pose);
  for (sgraph::Id id : doorways_ahead()) {
    const map::DoorwayPassage* door = map_.doorway(id);
    if (!door || planner_.graph().is_blocked(id)) continue;
    const double d = std::min(std::hypot(door->mouth1.x() - pose.x, door->mouth1.y() - pose.y),
                              std::hypot(door->mouth2.x() - pose.x, door->mouth2.y() - pose.y));
    if (d <= s_.detector.range + 0.5) return true;
  }
  return false;
}

void ReplanningNavigator::track(const sim::Pose2& pose) {
  // Progress along the route: the room the robot is in (a doorway's passage keeps the last).
  if (const auto room = map_.room_at(map::Point(pose.x, pose.y))) {
    last_room_ = *room;
    const auto& rooms = plan_.route.rooms;
    for (std::size_t k = room_index_; k < rooms.size(); ++k)
      if (rooms[k] == *room) {
        room_index_ = k;
        break;
      }
  }
}

sim::NavDecision ReplanningNavigator::on_scan(const sim::LidarScan& scan, const sim::Pose2& pose) {
  track(pose);
  for (sgraph::Id id : doorways_ahead()) {
    const map::DoorwayPassage* door = map_.doorway(id);
    if (!door || planner_.graph().is_blocked(id)) continue;
    const DoorObservation o = observe_doorway(*door, scan, s_.detector);
    int& streak = closed_streak_[id];
    streak = o.sight == DoorSight::Closed ? streak + 1 : 0;
    if (streak < s_.detector.confirm) continue;
    detections_.push_back({scan.time, id, o.distance, o.considered, o.hits});
    return mend(scan, pose, id);
  }
  return {};
}

sim::NavDecision ReplanningNavigator::mend(const sim::LidarScan& scan, const sim::Pose2& pose,
                                           sgraph::Id cut) {
  sim::NavDecision out;
  Replan rp;
  rp.time = scan.time;
  rp.doorway = cut;
  if (planner_.settings().mode == planner::Mode::Irrt) {
    // Plain IRRT* has no semantic graph to cut the doorway from.
    replans_.push_back(rp);
    out.kind = sim::NavDecision::Kind::Stop;
    out.stop_status = sim::RunStatus::PlanFailed;
    out.message = "doorway " + std::to_string(cut) + " seen closed; irrt cannot replan around it";
    return out;
  }
  const map::Point here(pose.x, pose.y);
  const semantic::Endpoint start{last_room_, plannable(here), ""};
  const auto t0 = std::chrono::steady_clock::now();
  planner_.block_doorway(cut);
  planner::Plan next = planner_.plan(start, plan_.goal, s_.replan_effort);
  rp.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rp.status = next.status;
  rp.solved = next.planned_subproblems;
  rp.reused = next.reused_subproblems;
  rp.length = next.length;
  if (s_.measure_scratch) {
    planner::SnavPlanner fresh(map_, planner_.settings());
    for (sgraph::Id d : planner_.graph().blocked_doorways()) fresh.block_doorway(d);
    const auto t1 = std::chrono::steady_clock::now();
    const planner::Plan scratch = fresh.plan(start, plan_.goal);
    rp.scratch_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (scratch.status == planner::PlanStatus::Success) rp.scratch_length = scratch.length;
  }
  replans_.push_back(rp);
  if (next.status != planner::PlanStatus::Success) {
    out.kind = sim::NavDecision::Kind::Stop;
    out.stop_status = next.status == planner::PlanStatus::NoRoute ? sim::RunStatus::NoRoute
                                                               : sim::RunStatus::PlanFailed;
    out.message =
        "doorway " + std::to_string(cut) + " seen closed: " +
        (next.status == planner::PlanStatus::NoRoute ? "no route is left" : "no path found around it");
    return out;
  }
  return adopt(next, here);
}

sim::NavDecision ReplanningNavigator::adopt(const planner::Plan& next, const map::Point& here) {
  sim::NavDecision out;
  plan_ = next;
  room_index_ = 0;
  closed_streak_.clear();
  out.kind = sim::NavDecision::Kind::NewPath;
  out.path = plan_.path;
  if (boost::geometry::distance(plan_.path.front(), here) > 1e-6)
    out.path.insert(out.path.begin(), here);  // from where the robot is
  return out;
}

sim::NavDecision ReplanningNavigator::on_stuck(const sim::Pose2& pose, double time) {
  (void)time;
  track(pose);
  const map::Point here(pose.x, pose.y);
  const semantic::Endpoint start{last_room_, plannable(here), ""};
  const planner::Plan next = planner_.plan(start, plan_.goal, s_.replan_effort);
  // No new plan from here: take up the old path again rather than give up on a guess.
  if (next.status != planner::PlanStatus::Success) return {};
  return adopt(next, here);
}

}  // namespace snav::nav
