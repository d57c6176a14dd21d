#include "snav/harness/run_report.h"

#include <set>

#include "snav/geometric/exact_optimum.h"
#include "snav/semantic/semantic_graph.h"

namespace snav::harness {

nlohmann::json tracking_json(const sim::TrackingBound& b) {
  return {{"course_status", sim::to_string(b.status)},
          {"course_cross_track_max_m", b.xte_max},
          {"margin_m", b.margin}};
}

nlohmann::json run_figures(const planner::Plan& plan, const sim::RunResult& r,
                           const sim::RobotModel& robot) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const sim::ContactEvent& c : r.contact_events)
    contacts.push_back({{"time_s", c.time},
                        {"at", {c.x, c.y}},
                        {"robot_geom", c.robot_geom},
                        {"other_geom", c.other_geom}});
  return {{"time_to_goal_s", r.time_to_goal},
          {"sim_time_s", r.sim_time},
          {"planned_length_m", r.planned_length},
          {"driven_length_m", r.driven_length},
          {"cross_track_error_m", {{"rms", r.xte_rms}, {"max", r.xte_max}}},
          {"min_clearance_m", r.min_clearance},
          {"footprint_radius_m", r.footprint_radius},
          {"max_sink_m", r.max_sink},
          {"motion",
           {{"straight_time_s", r.motion.straight_time},
            {"commanded_speed_mps", r.motion.commanded_speed},
            {"measured_speed_mps", r.motion.measured_speed},
            {"speed_ratio", r.motion.straight_time > 0 ? nlohmann::json(r.motion.speed_ratio())
                                                        : nlohmann::json()},
            {"wheel_travel_m", r.motion.wheel_travel},
            {"wheel_slip", r.motion.wheel_slip()}}},
          {"recoveries", r.recoveries},
          {"contact_events", contacts},
          {"steps", r.steps},
          {"robot",
           {{"name", robot.name},
            {"source", robot.source},
            {"wheel_radius_m", robot.drive.wheel_radius},
            {"wheel_separation_m", robot.drive.separation},
            {"driven_wheels", robot.drive.left_joints.size() + robot.drive.right_joints.size()},
            {"profile", robot.profile.source}}},
          {"plan",
           {{"status", planner::to_string(plan.status)},
            {"route_rooms", plan.route.rooms},
            {"route_doorways", plan.route.doorways},
            {"length_m", plan.length},
            {"samples", plan.samples}}}};
}

void add_perception(eval::CaseResult& result, const map::GlobalMap& m,
                    const semantic::Endpoint& from, const semantic::Endpoint& to, double radius,
                    const std::vector<sgraph::Id>& block, bool replan,
                    const std::vector<nav::Detection>& detections,
                    const std::vector<nav::Replan>& replans, const sim::RunResult& run) {
  // Whether the door was closed at time t, from the simulation's log (for grading only:
  // the navigator never sees it).
  auto closed_at = [&](long door, double t) {
    bool closed = !m.doorway(door)->open;
    for (const sim::DoorChangeLog& e : run.door_log)
      if (e.door == door && e.time <= t + 1e-9) closed = e.closed;
    return closed;
  };
  eval::Perception p;
  p.replan = replan;
  p.scans = run.scans;
  std::set<sgraph::Id> seen_closed;
  for (const nav::Detection& d : detections) {
    const bool real = closed_at(d.doorway, d.time);
    p.false_detections += !real;
    if (real) seen_closed.insert(d.doorway);
    // Latency: from the door's last closing before the detection.
    std::optional<double> since;
    for (const sim::DoorChangeLog& e : run.door_log)
      if (e.door == d.doorway && e.closed && e.time <= d.time + 1e-9) since = d.time - e.time;
    p.detections.push_back({d.time, d.doorway, d.distance, d.considered, d.hits, !real, since});
  }
  // Wall-clock times live in `wall` only: everything else in a result repeats exactly.
  eval::WallTimes& wall = result.wall ? *result.wall : result.wall.emplace();
  std::vector<double> scratch_s;
  for (const nav::Replan& r : replans) {
    // A from-scratch plan's length, where one was made for comparison (stress runs).
    p.replans.push_back({r.time, r.doorway, r.solved, r.reused, planner::to_string(r.status),
                         r.length, r.scratch_length});
    wall.replan_s.push_back(r.wall_seconds);
    if (r.scratch_seconds) scratch_s.push_back(*r.scratch_seconds);
  }
  if (!scratch_s.empty()) wall.replan_from_scratch_s = scratch_s;
  for (const sim::DoorChangeLog& e : run.door_log) p.door_log.push_back({e.time, e.door, e.closed});
  result.perception = p;
  // Was there a way at all with the doors that were shut at the end (and the cut ones)?
  std::set<sgraph::Id> shut(block.begin(), block.end());
  for (const sim::DoorChangeLog& e : run.door_log)
    if (closed_at(e.door, run.sim_time)) shut.insert(e.door);
  semantic::SemanticGraph g(m);
  for (sgraph::Id d : shut) g.block_doorway(d);
  result.route_existed = g.search(from.room, to.room).found();
  // The detour: what was driven against the optimum had the closures been known in advance.
  if (!seen_closed.empty() && run.status == sim::RunStatus::Success) {
    const geometric::ExactOptimum exact(m.free_space_excluding(seen_closed, {}), radius);
    if (const std::optional<double> best = exact.shortest(from.point, to.point))
      result.detour = eval::Detour{run.driven_length, *best, run.driven_length / *best};
  }
}

}  // namespace snav::harness
