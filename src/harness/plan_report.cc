#include "snav/harness/plan_report.h"

#include <cstdio>

#include "snav/map/map_svg.h"

namespace snav::harness {

namespace {
std::string room_label(const map::GlobalMap& m, sgraph::Id id) {
  const map::RoomContour* r = m.room(id);
  return (r && !r->name.empty() ? r->name + " (" + std::to_string(id) + ")"
                                : "room " + std::to_string(id));
}
}  // namespace

nlohmann::json points_json(const std::vector<map::Point>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const map::Point& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

nlohmann::json settings_json(const planner::PlannerSettings& s) {
  return {{"mode", planner::to_string(s.mode)},
          {"planner", s.planner},
          {"time_budget_s", s.time_budget},
          {"iterations", s.iterations},
          {"seed", s.seed},
          {"robot_radius_m", s.robot_radius},
          {"schedule", planner::to_string(s.schedule)},
          {"carry_budget", s.carry_budget},
          {"stop_when_straight", s.stop_when_straight},
          {"threads", s.threads},
          {"shorten", s.shorten},
          {"shorten_rounds", s.shorten_rounds},
          {"tighten", s.tighten},
          {"doorway_goals", s.doorway_goals},
          {"irrt_validity", planner::irrt_validity_name(s.irrt_validity)},
          {"motion_resolution_m", s.motion_resolution},
          {"edge_cost", semantic::to_string(s.semantic.edge_cost)},
          {"doorway_penalty", s.semantic.doorway_penalty}};
}

nlohmann::json plan_json(const map::GlobalMap& m, const planner::Plan& p,
                         std::optional<double> optimum,
                         const std::vector<map::Point>& optimum_path) {
  nlohmann::json subs = nlohmann::json::array();
  for (const planner::SubproblemResult& s : p.subproblems)
    subs.push_back({{"room", s.problem.room},
                    {"start", {s.problem.start.x(), s.problem.start.y()}},
                    {"goal", {s.problem.goal.x(), s.problem.goal.y()}},
                    {"doorways", s.problem.doorways},
                    {"solved", s.result.solved},
                    {"reused", s.reused},
                    {"length_m", s.result.length},
                    {"samples", s.result.samples},
                    {"validity_checks", s.result.validity_checks},
                    {"seconds", s.result.seconds},
                    {"planner_runs", s.result.runs},
                    {"straight", s.result.straight},
                    {"approached", s.result.approached},
                    {"wall_limited", s.result.wall_limited}});
  nlohmann::json j = {{"status", planner::to_string(p.status)},
                      {"start",
                       {{"text", p.start.text},
                        {"room", p.start.room},
                        {"point", {p.start.point.x(), p.start.point.y()}}}},
                      {"goal",
                       {{"text", p.goal.text},
                        {"room", p.goal.room},
                        {"point", {p.goal.point.x(), p.goal.point.y()}}}},
                      {"route",
                       {{"status", semantic::to_string(p.route.status)},
                        {"rooms", p.route.rooms},
                        {"doorways", p.route.doorways},
                        {"cost", p.route.cost}}},
                      {"subproblems", subs},
                      {"raw_length_m", p.raw_length},
                      {"length_m", p.length},
                      {"samples", p.samples},
                      {"planned_subproblems", p.planned_subproblems},
                      {"solved_subproblems", p.solved_subproblems},
                      {"reused_subproblems", p.reused_subproblems},
                      {"path", points_json(p.path)},
                      {"raw_path", points_json(p.raw_path)},
                      {"timing",
                       {{"semantic_s", p.semantic_seconds},
                        {"geometric_s", p.geometric_seconds},
                        {"shorten_s", p.shorten_seconds},
                        {"total_s", p.total_seconds}}}};
  (void)m;
  if (optimum) {
    j["optimum_m"] = *optimum;
    j["optimum_path"] = points_json(optimum_path);
    if (p.status == planner::PlanStatus::Success && *optimum > 0)
      j["ratio_to_optimum"] = p.length / *optimum;
  }
  return j;
}

std::string plan_text(const map::GlobalMap& m, const planner::Plan& p, std::optional<double> optimum) {
  std::string out;
  char line[512];
  if (p.route.found()) {
    out += "route: " + room_label(m, p.route.rooms[0]);
    for (std::size_t k = 0; k < p.route.doorways.size(); ++k)
      out += " -> d" + std::to_string(p.route.doorways[k]) + " -> " +
             room_label(m, p.route.rooms[k + 1]);
    std::snprintf(line, sizeof line, "   (cost %.2f, %d expansions)\n", p.route.cost,
                  p.route.expanded);
    out += line;
  } else {
    out += "route: none (NoRoute)\n";
  }
  for (std::size_t k = 0; k < p.subproblems.size(); ++k) {
    const planner::SubproblemResult& s = p.subproblems[k];
    std::snprintf(
        line, sizeof line,
        "  sub %zu: (%.2f, %.2f) -> (%.2f, %.2f) via %s: %s%s, %.2f m, %ld samples, %.3f s\n",
        k + 1, s.problem.start.x(), s.problem.start.y(), s.problem.goal.x(), s.problem.goal.y(),
        s.problem.room ? room_label(m, s.problem.room).c_str() : "F_R",
        s.result.solved ? "solved" : "FAILED", s.reused ? " (reused)" : "", s.result.length,
        s.result.samples, s.result.seconds);
    out += line;
  }
  std::snprintf(line, sizeof line, "status %s: path %.3f m (raw %.3f m)", planner::to_string(p.status),
                p.length, p.raw_length);
  out += line;
  if (optimum) {
    std::snprintf(line, sizeof line, ", optimum %.3f m", *optimum);
    out += line;
    if (p.status == planner::PlanStatus::Success && *optimum > 0) {
      std::snprintf(line, sizeof line, ", ratio %.4f", p.length / *optimum);
      out += line;
    }
  }
  std::snprintf(line, sizeof line,
                "\nsamples %ld, planning %.3f s (semantic %.6f s, shortening %.4f s)\n", p.samples,
                p.total_seconds, p.semantic_seconds, p.shorten_seconds);
  out += line;
  return out;
}

std::string plan_svg(const map::GlobalMap& m, const planner::Plan& p,
                     const std::vector<map::Point>& optimum_path) {
  map::MapSvg svg(m);
  svg.add_map();
  for (sgraph::Id id : p.route.rooms)
    if (const map::RoomContour* r = m.room(id)) svg.add_polygon(r->polygon, "#3fa34d", 0.25);
  if (!optimum_path.empty()) svg.add_polyline(optimum_path, "#2e7d32", 1.5);
  if (!p.raw_path.empty()) svg.add_polyline(p.raw_path, "#999999", 1.5);
  if (!p.path.empty()) svg.add_polyline(p.path, "#1565c0", 3);
  for (std::size_t k = 0; k + 1 < p.subproblems.size(); ++k)
    svg.add_marker(p.subproblems[k].problem.goal, "#ef6c00", "");
  svg.add_marker(p.start.point, "#1565c0", "start");
  svg.add_marker(p.goal.point, "#c62828", "goal");
  return svg.str();
}

}  // namespace snav::harness
