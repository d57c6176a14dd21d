#include "cli/run_report.h"

namespace snav::cli {

std::optional<sim::RunStatus> undrivable(const snav::Plan& plan) {
  switch (plan.status) {
    case snav::PlanStatus::NoRoute:
      return sim::RunStatus::NoRoute;
    case snav::PlanStatus::PlanFailed:
      return sim::RunStatus::PlanFailed;
    case snav::PlanStatus::Success:
      return std::nullopt;
  }
  return sim::RunStatus::PlanFailed;
}

nlohmann::json run_json(const snav::Plan& plan, const sim::RunResult& r,
                        const sim::RobotModel& robot) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const sim::ContactEvent& c : r.contact_events)
    contacts.push_back({{"time_s", c.time},
                        {"at", {c.x, c.y}},
                        {"robot_geom", c.robot_geom},
                        {"other_geom", c.other_geom}});
  return {{"status", sim::to_string(r.status)},
          {"message", r.message},
          {"time_to_goal_s", r.time_to_goal},
          {"sim_time_s", r.sim_time},
          {"planned_length_m", r.planned_length},
          {"driven_length_m", r.driven_length},
          {"cross_track_error_m", {{"rms", r.xte_rms}, {"max", r.xte_max}}},
          {"min_clearance_m", r.min_clearance},
          {"footprint_radius_m", r.footprint_radius},
          {"max_sink_m", r.max_sink},
          {"contacts", r.contacts},
          {"contact_events", contacts},
          {"steps", r.steps},
          {"robot",
           {{"name", robot.name},
            {"source", robot.source},
            {"wheel_radius_m", robot.drive.wheel_radius},
            {"wheel_separation_m", robot.drive.separation}}},
          {"plan",
           {{"status", snav::to_string(plan.status)},
            {"route_rooms", plan.route.rooms},
            {"route_doorways", plan.route.doorways},
            {"length_m", plan.length},
            {"samples", plan.samples}}}};
}

}  // namespace snav::cli
