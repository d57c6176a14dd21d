#include "cli/demo_command.h"

#include <iostream>
#include <memory>

#include "build_info.h"
#include "cli/exit_codes.h"
#include "cli/map_summary.h"
#include "cli/output_file.h"
#include "cli/scene_options.h"
#include "map/map_svg.h"

namespace snav::cli {
namespace {

struct DemoArgs {
  std::string scene = std::string(kSourceDir) + "/scenes/snav_paper.yaml";
  std::string out = "out/demo";
};

int run_demo(const DemoArgs& a) {
  SceneOptions so;
  so.scene = a.scene;
  LoadedMap lm = load_map(so);
  std::cout << map_summary_text(lm.loaded.scene, lm.map);
  map::MapSvg svg(lm.map);
  svg.add_sdf();
  svg.add_map();
  const std::string path = a.out + "/map.svg";
  write_file_atomic(path, svg.str());
  std::cout << "map drawn to " << path << " (room contours, doorways, SDF heat map)\n";
  return kExitDone;
}

}  // namespace

void add_demo_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "Run the main job on the bundled paper map");
  cmd->add_option("--scene", args->scene, "Scene to use")->capture_default_str();
  cmd->add_option("--out", args->out, "Folder for the outputs")->capture_default_str();
  cmd->callback([args, &run] { run = [args] { return run_demo(*args); }; });
}

}  // namespace snav::cli
