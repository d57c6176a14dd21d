// Drives one query of the paper map three ways through the same MuJoCo loop and judges them
// alike: S-Nav with the harness's controller, the grid A* planner of grid_astar_planner.h,
// and that planner's path tracked by the pure pursuit of pure_pursuit_controller.h.
//   snav_plug_points_example SOURCE_DIR
#include <iostream>
#include <memory>

#include "grid_astar_planner.h"
#include "pure_pursuit_controller.h"
#include "snav/harness/case_runner.h"

int main(int argc, char** argv) {
  using namespace snav;
  const std::string root = argc > 1 ? argv[1] : ".";
  harness::CaseSpec spec;
  spec.scene.scene = root + "/scenes/snav_paper.yaml";
  spec.robot = root + "/models/diffbot.urdf";
  spec.from = "kitchen";
  spec.to = "lounge";
  spec.planner.iterations = 1500;
  spec.planner.robot_radius = 0;  // the robot's own planning radius

  harness::CaseRunner runner;
  nlohmann::json out = nlohmann::json::object();
  const auto report = [&](const std::string& name) {
    const harness::CaseRunner::Outcome o = runner.run(spec);
    out[name] = {{"mode", o.result.mode},
                 {"status", o.result.status_name()},
                 {"planned_m", o.plan.length},
                 {"ratio_to_optimum", o.optimum ? o.plan.length / *o.optimum : 0.0},
                 {"time_to_goal_s", o.run.time_to_goal},
                 {"metrics", o.result.metrics ? o.result.metrics->to_json() : nlohmann::json()}};
    return o.run.status == sim::RunStatus::Success;
  };
  bool ok = report("snav");
  // The planner plug point: every case of this runner now plans on the grid.
  runner.set_planner([](const map::GlobalMap&) { return std::make_unique<examples::GridAStarPlanner>(); });
  ok = report("grid_astar") && ok;
  // The controller plug point: and tracks with plain pure pursuit.
  runner.set_controller([] { return std::make_unique<examples::PurePursuitController>(); });
  ok = report("grid_astar+pure_pursuit") && ok;
  std::cout << out.dump(2) << "\n";
  return ok ? 0 : 1;
}
