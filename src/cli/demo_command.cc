#include "cli/demo_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/json_output.h"
#include "cli/scene_options.h"
#include "snav/build_info.h"
#include "snav/geometric/exact_optimum.h"
#include "snav/harness/case_runner.h"
#include "snav/harness/map_summary.h"
#include "snav/harness/plan_report.h"
#include "snav/map/map_svg.h"
#include "snav/os/output_file.h"
#include "snav/semantic/endpoint.h"
#include "snav/sim/rollout.h"
#ifdef SNAV_WITH_RENDER
#include "snav/harness/plan_overlays.h"
#endif
#include "snav/planner/snav_planner.h"
#include "snav/sim/tracking_bound.h"
#include "snav/sim/urdf_importer.h"

namespace snav::cli {
namespace {

struct DemoArgs {
  std::string scene = std::string(kSourceDir) + "/scenes/snav_paper.yaml";
  std::string out = "out/demo";
  std::string from = "kitchen", to = "lounge";
  double time = 0.1;
  long iterations = 0;
  bool json = false;
};

int demo(const DemoArgs& a, JsonOutput& json) {
  SceneOptions so;
  so.scene = a.scene;
  os::check_outputs(
      {scene_inputs(so), {}, {{a.out, {"map.svg", "plan.svg", "run.mp4", "summary.png"}}}});
  harness::CaseRunner runner;
  const LoadedMap& lm = runner.scene(so);
  print_warnings(lm);
  std::cout << harness::map_summary_text(lm.loaded.scene, lm.map);
  map::MapSvg svg(lm.map);
  svg.add_sdf();
  svg.add_map();
  const std::string map_path = a.out + "/map.svg";
  os::write_file_atomic(map_path, svg.str());
  std::cout << "map drawn to " << map_path << " (room contours, doorways, SDF heat map)\n\n";

  // Plan across the building with S-Nav (sps) for the project's diffbot, with a margin beyond
  // its footprint, compare with the exact optimum for that radius, and drive it in MuJoCo.
  harness::CaseSpec spec;
  spec.scene = so;
  spec.robot = std::string(kSourceDir) + "/models/diffbot.urdf";
  spec.from = a.from;
  spec.to = a.to;
  spec.planner.time_budget = a.time;
  spec.planner.iterations = a.iterations;
  spec.planner.robot_radius = 0;  // the robot's own planning radius
  spec.replan = false;            // no door moves: the plan is driven as it is
  harness::ObserverFactory observe;
#ifdef SNAV_WITH_RENDER
  render::RenderSettings video;
  video.video = a.out + "/run.mp4";
  video.summary = a.out + "/summary.png";
  std::shared_ptr<render::RunRenderer> renderer;
  observe = [&](const map::GlobalMap& m, const planner::Plan& plan) {
    renderer = std::make_shared<render::RunRenderer>(m, harness::plan_overlays(plan), video);
    return renderer;
  };
#endif
  const harness::CaseRunner::Outcome o = runner.run(spec, observe);
  const planner::Plan& plan = o.plan;
  std::printf("plan %s -> %s (mode sps, %.3g s, radius %.2f m):\n", a.from.c_str(), a.to.c_str(),
              spec.planner.time_budget, o.radius);
  std::cout << harness::plan_text(lm.map, plan, o.optimum);
  const std::string plan_path = a.out + "/plan.svg";
  os::write_file_atomic(plan_path, harness::plan_svg(lm.map, plan, o.optimum_path));
  std::cout << "plan drawn to " << plan_path
            << " (F_R tinted, subproblem goals, path in blue, optimum in green)\n";
  nlohmann::json doc = {{"files", {{"map", map_path}, {"plan", plan_path}}}};
  eval::CaseResult result = o.result;
  result.case_id = "demo";
  result.pass = o.run.status == sim::RunStatus::Success;
  result.provenance = harness::provenance_json();
  if (plan.status != planner::PlanStatus::Success) {
    doc["result"] = result.to_json();
    json.print(doc);
    return kExitFailure;
  }

  const sim::RunResult& run = o.run;
  std::printf(
      "\ndrive (diffbot in MuJoCo): %s, %.2f m in %.2f s simulated, "
      "cross-track rms %.3f m, %d contact(s), %.0fx real time\n",
      sim::to_string(run.status), run.driven_length, run.sim_time, run.xte_rms, run.contacts,
      run.real_time_factor());
#ifdef SNAV_WITH_RENDER
  std::printf("video of the run: %s (%d frames, top-down); summary image: %s\n",
              video.video.c_str(), renderer ? renderer->frames() : 0, video.summary.c_str());
#endif
#ifdef SNAV_WITH_RENDER
  doc["files"]["video"] = video.video;
  doc["files"]["summary"] = video.summary;
#endif
  doc["result"] = result.to_json();
  json.print(doc);
  return run.status == sim::RunStatus::Success ? kExitDone : kExitFailure;
}

/// With --json, what the demo prints goes to stderr and the document to stdout.
int run_demo(const DemoArgs& a) {
  JsonOutput json(a.json);
  return demo(a, json);
}

}  // namespace

void add_demo_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "Run the main job on the bundled paper map");
  cmd->add_option("--scene", args->scene, "Scene to use")->capture_default_str();
  cmd->add_option("--out", args->out, "Folder for the outputs")->capture_default_str();
  cmd->add_option("--from", args->from, "Start of the demo's plan")->capture_default_str();
  cmd->add_option("--to", args->to, "Goal of the demo's plan")->capture_default_str();
  cmd->add_option("--time", args->time, "Planning budget, seconds")->capture_default_str();
  cmd->add_option("--iterations", args->iterations,
                  "Iteration bound instead of a time (reproducible)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json,
                "Print the files made and the run's result as one JSON document on stdout");
  cmd->callback([args, &run] { run = [args] { return run_demo(*args); }; });
}

}  // namespace snav::cli
