#include "cli/demo_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "snav/build_info.h"
#include "cli/exit_codes.h"
#include "cli/map_summary.h"
#include "cli/output_file.h"
#include "cli/plan_report.h"
#include "cli/scene_options.h"
#include "snav/geometric/exact_optimum.h"
#include "snav/map/map_svg.h"
#include "snav/semantic/endpoint.h"
#include "snav/sim/rollout.h"
#ifdef SNAV_WITH_RENDER
#include "cli/plan_overlays.h"
#endif
#include "snav/sim/tracking_bound.h"
#include "snav/sim/urdf_importer.h"
#include "snav/planner/snav_planner.h"

namespace snav::cli {
namespace {

struct DemoArgs {
  std::string scene = std::string(kSourceDir) + "/scenes/snav_paper.yaml";
  std::string out = "out/demo";
  std::string from = "kitchen", to = "lounge";
  double time = 0.1;
  long iterations = 0;
};

int run_demo(const DemoArgs& a) {
  SceneOptions so;
  so.scene = a.scene;
  LoadedMap lm = load_map(so);
  std::cout << map_summary_text(lm.loaded.scene, lm.map);
  map::MapSvg svg(lm.map);
  svg.add_sdf();
  svg.add_map();
  const std::string map_path = a.out + "/map.svg";
  write_file_atomic(map_path, svg.str());
  std::cout << "map drawn to " << map_path << " (room contours, doorways, SDF heat map)\n\n";

  // Plan across the building with S-Nav (sps) for the project's diffbot, with a margin beyond
  // its footprint, and compare with the exact optimum for that radius.
  const sim::RobotModel robot = sim::import_urdf(std::string(kSourceDir) + "/models/diffbot.urdf");
  planner::PlannerSettings settings;
  settings.time_budget = a.time;
  settings.iterations = a.iterations;
  sim::RunSettings rs;
  rs.scene.wall_height = lm.loaded.scene.wall_height;
  settings.robot_radius =
      sim::planning_radius(robot, sim::measure_tracking_bound(robot, rs).margin);
  planner::SnavPlanner planner(lm.map, settings);
  const semantic::Endpoint from = semantic::resolve_endpoint(a.from, lm.map);
  const semantic::Endpoint to = semantic::resolve_endpoint(a.to, lm.map);
  const planner::Plan plan = planner.plan(from, to);
  std::vector<map::Point> best_path;
  const geometric::ExactOptimum exact(lm.map.free_space(), settings.robot_radius);
  const std::optional<double> best = exact.shortest(from.point, to.point, &best_path);
  std::printf("plan %s -> %s (mode sps, %.3g s, radius %.2f m):\n", a.from.c_str(), a.to.c_str(),
              settings.time_budget, settings.robot_radius);
  std::cout << plan_text(lm.map, plan, best);
  const std::string plan_path = a.out + "/plan.svg";
  write_file_atomic(plan_path, plan_svg(lm.map, plan, best_path));
  std::cout << "plan drawn to " << plan_path
            << " (F_R tinted, subproblem goals, path in blue, optimum in green)\n";
  if (plan.status != planner::PlanStatus::Success) return kExitFailure;

  // Drive it in MuJoCo.
#ifdef SNAV_WITH_RENDER
  render::RenderSettings video;
  video.video = a.out + "/run.mp4";
  video.summary = a.out + "/summary.png";
  render::RunRenderer renderer(lm.map, plan_overlays(plan), video);
  const sim::RunResult run = sim::drive_path(lm.map, robot, plan.path, rs, &renderer);
#else
  const sim::RunResult run = sim::drive_path(lm.map, robot, plan.path, rs);
#endif
  std::printf(
      "\ndrive (diffbot in MuJoCo): %s, %.2f m in %.2f s simulated, "
      "cross-track rms %.3f m, %d contact(s), %.0fx real time\n",
      sim::to_string(run.status), run.driven_length, run.sim_time, run.xte_rms, run.contacts,
      run.real_time_factor());
#ifdef SNAV_WITH_RENDER
  std::printf("video of the run: %s (%d frames, top-down); summary image: %s\n",
              video.video.c_str(), renderer.frames(), video.summary.c_str());
#endif
  return run.status == sim::RunStatus::Success ? kExitDone : kExitFailure;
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
  cmd->callback([args, &run] { run = [args] { return run_demo(*args); }; });
}

}  // namespace snav::cli
