#include "cli/plan_command.h"

#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/planner_options.h"
#include "cli/scene_options.h"
#include "snav/harness/jobs.h"
#include "snav/harness/plan_report.h"
#include "snav/os/output_file.h"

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
  harness::PlanJob job;
  job.from = a.from;
  job.to = a.to;
  job.settings = a.planner.resolve();
  job.block = a.block;
  job.avoid = a.avoid;
  job.optimum = !a.no_optimum;
  os::CommandFiles files{scene_inputs(a.scene), {}, {}};
  if (!a.svg.empty()) files.outputs.push_back(a.svg);
  os::check_outputs(files);
  LoadedMap lm = load_scene_map(a.scene);
  if (job.settings.mode == planner::Mode::Irrt && (!a.block.empty() || !a.avoid.empty()))
    std::cerr
        << "warning: irrt has no semantic layer: --block-door and --avoid-room do not reach it\n";
  const harness::PlanJobResult r = harness::run_plan_job(lm.map, job);
  if (!a.svg.empty()) {
    os::write_file_atomic(a.svg, harness::plan_svg(lm.map, r.plan, r.optimum_path));
    std::cerr << "wrote " << a.svg << "\n";
  }
  if (a.json)
    std::cout << harness::plan_document(lm.map, job, r, a.scene.scene).dump(2) << "\n";
  else
    std::cout << harness::plan_text(lm.map, r.plan, r.optimum);
  return r.plan.status == planner::PlanStatus::Success ? kExitDone : kExitFailure;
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
