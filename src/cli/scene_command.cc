#include "cli/scene_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "snav/os/output_file.h"
#include "snav/semantic/endpoint.h"
#include "snav/sim/mjcf_builder.h"
#include "snav/sim/mujoco_world.h"
#include "snav/sim/urdf_importer.h"

namespace snav::cli {
namespace {

struct SceneArgs {
  SceneOptions scene;
  std::string robot, out, at;
  bool json = false;
};

int run_scene(const SceneArgs& a) {
  os::CommandFiles files{scene_inputs(a.scene), {a.out}, {}};
  for (const std::string& in : robot_inputs(a.robot)) files.inputs.push_back(in);
  os::check_outputs(files);
  LoadedMap lm = load_scene_map(a.scene);
  sim::SceneSettings s;
  s.wall_height = lm.loaded.scene.wall_height;
  std::optional<sim::RobotModel> robot;
  std::optional<sim::RobotPlacement> place;
  if (!a.robot.empty()) {
    robot = sim::import_urdf(a.robot);
    for (const std::string& w : robot->warnings) std::cerr << "warning: " << w << "\n";
    const semantic::Endpoint at =
        semantic::resolve_endpoint(a.at.empty() ? lm.map.rooms().front().name.empty()
                                                      ? std::to_string(lm.map.rooms().front().id)
                                                      : lm.map.rooms().front().name
                                                : a.at,
                                   lm.map);
    place = sim::RobotPlacement{&*robot, at.point.x(), at.point.y(), 0.0};
  }
  const std::string xml = sim::build_mjcf(lm.map, s, place);
  // Compile it here too: a scene that MuJoCo refuses or warns about is not written.
  sim::ModelPtr model = sim::load_model_from_xml(xml);
  for (const std::string& w : sim::take_mujoco_warnings())
    std::cerr << "warning: MuJoCo: " << w << "\n";
  os::write_file_atomic(a.out, xml);
  std::cerr << "wrote " << a.out << " (" << model->ngeom << " geoms, " << model->nbody
            << " bodies, " << model->nmocap << " doors)\n";
  if (a.json)
    std::cout
        << nlohmann::json{{"out", a.out},
                          {"scene", a.scene.scene},
                          {"geoms", model->ngeom},
                          {"bodies", model->nbody},
                          {"doors", model->nmocap},
                          {"robot", a.robot.empty() ? nlohmann::json() : nlohmann::json(a.robot)}}
               .dump(2)
        << "\n";
  return kExitDone;
}

}  // namespace

void add_scene_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<SceneArgs>();
  CLI::App* cmd = app.add_subcommand(
      "scene", "Extrude a scene into MJCF (walls, doorways, door bodies, robot)");
  add_scene_options(*cmd, a->scene);
  cmd->add_option("--robot", a->robot, "URDF of a differential-drive robot to place in the scene");
  cmd->add_option("--at", a->at,
                  "Where the robot stands: x,y, a room id or name (default: the first room)");
  cmd->add_option("-o,--out", a->out, "MJCF file to write")->required();
  cmd->add_flag("--json", a->json, "Print what was written as one JSON document on stdout");
  cmd->callback([a, &run] { run = [a] { return run_scene(*a); }; });
}

}  // namespace snav::cli
