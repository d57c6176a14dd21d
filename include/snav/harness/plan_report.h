// A plan as text, JSON and SVG, for `snav plan` and the benchmark's per-run rows.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "snav/map/global_map.h"
#include "snav/planner/plan.h"
#include "snav/planner/planner_settings.h"

namespace snav::harness {

nlohmann::json settings_json(const planner::PlannerSettings& s);
/// Points as [[x, y], ...].
nlohmann::json points_json(const std::vector<map::Point>& points);
/// The plan; `optimum` (the exact shortest length) adds it, its polyline `optimum_path` and
/// the plan's ratio to it.
nlohmann::json plan_json(const map::GlobalMap& map, const planner::Plan& plan,
                         std::optional<double> optimum,
                         const std::vector<map::Point>& optimum_path = {});
std::string plan_text(const map::GlobalMap& map, const planner::Plan& plan,
                      std::optional<double> optimum);
/// The map with F_R tinted, the subproblem goals, the raw and shortened paths and the optimum.
std::string plan_svg(const map::GlobalMap& map, const planner::Plan& plan,
                     const std::vector<map::Point>& optimum_path);

}  // namespace snav::harness
