#include "cli/plan_command.h"

#include <algorithm>
#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "snav/harness/map_summary.h"
#include "snav/os/output_file.h"
#include "snav/harness/plan_report.h"
#include "cli/planner_options.h"
#include "cli/scene_options.h"
#include "snav/geometric/exact_optimum.h"
#include "snav/geometric/path_shortener.h"
#include "snav/semantic/endpoint.h"
#include "snav/planner/snav_planner.h"

namespace snav::cli {
namespace {

struct PlanArgs {
  SceneOptions scene;
  PlannerOptions planner;
  std::string from, to, svg;
  std::vector<sgraph::Id> block, avoid;
  bool json = false, no_optimum = false;
};

int run_plan(const PlanArgs& a) {
  const planner::PlannerSettings settings = a.planner.resolve();
  LoadedMap lm = load_scene_map(a.scene);
  const semantic::Endpoint from = semantic::resolve_endpoint(a.from, lm.map);
  const semantic::Endpoint to = semantic::resolve_endpoint(a.to, lm.map);
  // A forbidden room may not be entered, so a query that starts or ends in one is a
  // contradiction in the input, not a NoRoute.
  for (const semantic::Endpoint* e : {&from, &to})
    if (std::find(a.avoid.begin(), a.avoid.end(), e->room) != a.avoid.end())
      throw std::invalid_argument(std::string(e == &from ? "--from" : "--to") + " '" + e->text +
                                  "' lies in room " + std::to_string(e->room) +
                                  ", which --avoid-room forbids (fix: drop --avoid-room " +
                                  std::to_string(e->room) + " or move the endpoint)");
  planner::SnavPlanner planner(lm.map, settings);
  for (sgraph::Id d : a.block) planner.block_doorway(d);
  for (sgraph::Id r : a.avoid) planner.forbid_room(r);
  if (settings.mode == planner::Mode::Irrt && (!a.block.empty() || !a.avoid.empty()))
    std::cerr
        << "warning: irrt has no semantic layer: --block-door and --avoid-room do not reach it\n";
  const planner::Plan plan = planner.plan(from, to);

  std::optional<double> optimum;
  std::vector<map::Point> optimum_path;
  if (!a.no_optimum) {
    const std::set<sgraph::Id> blocked(a.block.begin(), a.block.end()),
        avoided(a.avoid.begin(), a.avoid.end());
    const bool semantic_edits = settings.mode != planner::Mode::Irrt;
    const geometric::ExactOptimum exact(
        semantic_edits ? lm.map.free_space_excluding(blocked, avoided) : lm.map.free_space(),
        settings.robot_radius);
    optimum = exact.shortest(from.point, to.point, &optimum_path);
  }
  nlohmann::json j = harness::plan_json(lm.map, plan, optimum, optimum_path);
  if (plan.status == planner::PlanStatus::Success)
    j["valid_exact"] = geometric::path_is_valid(lm.map, plan.path, settings.robot_radius - 1e-3);
  if (!a.svg.empty()) {
    os::write_file_atomic(a.svg, harness::plan_svg(lm.map, plan, optimum_path));
    std::cerr << "wrote " << a.svg << "\n";
  }
  if (a.json) {
    j["settings"] = harness::settings_json(settings);
    j["scene"] = a.scene.scene;
    j["provenance"] = harness::provenance_json();
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << harness::plan_text(lm.map, plan, optimum);
  }
  return plan.status == planner::PlanStatus::Success ? kExitDone : kExitFailure;
}

}  // namespace

void add_plan_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan one query with S-Nav and compare it with the exact optimum");
  add_scene_options(*cmd, a->scene);
  cmd->add_option("--from", a->from, "Start: x,y, a room id or a room name")->required();
  cmd->add_option("--to", a->to, "Goal: x,y, a room id or a room name")->required();
  add_planner_options(*cmd, a->planner);
  cmd->add_option("--block-door", a->block, "Doorway ids cut from the semantic graph");
  cmd->add_option("--avoid-room", a->avoid, "Room ids cut from the semantic graph");
  cmd->add_option("--svg", a->svg, "Draw the map, F_R, subproblem goals and the path");
  cmd->add_flag("--no-optimum", a->no_optimum,
                "Skip the exact optimum (shortest path for the robot's disc)");
  cmd->add_flag("--json", a->json, "Print the plan as one JSON document on stdout");
  cmd->callback([a, &run] { run = [a] { return run_plan(*a); }; });
}

}  // namespace snav::cli
