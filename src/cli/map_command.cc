#include "cli/map_command.h"

#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "snav/harness/jobs.h"
#include "snav/harness/map_summary.h"
#include "snav/map/map_svg.h"
#include "snav/os/output_file.h"

namespace snav::cli {
namespace {

struct MapArgs {
  SceneOptions scene;
  std::string svg;
  bool sdf = false;
  bool json = false;
};

int run_map(const MapArgs& a) {
  os::CommandFiles files{scene_inputs(a.scene), {}, {}};
  if (!a.svg.empty()) files.outputs.push_back(a.svg);
  os::check_outputs(files);
  LoadedMap lm = load_scene_map(a.scene);
  if (!a.svg.empty()) {
    map::MapSvg svg(lm.map);
    if (a.sdf) svg.add_sdf();
    svg.add_map();
    os::write_file_atomic(a.svg, svg.str());
    std::cerr << "wrote " << a.svg << "\n";
  }
  if (a.json) {
    std::cout << harness::map_document(lm).dump(2) << "\n";
  } else {
    std::cout << harness::map_summary_text(lm.loaded.scene, lm.map);
  }
  return kExitDone;
}

}  // namespace

void add_map_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* cmd =
      app.add_subcommand("map", "Load a scene, rebuild the global map, summarise and draw it");
  add_scene_options(*cmd, args->scene);
  cmd->add_option("--svg", args->svg, "Write the map as SVG to this file");
  cmd->add_flag("--sdf", args->sdf, "Draw the signed distance field as a heat map in the SVG");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON document on stdout");
  cmd->callback([args, &run] { run = [args] { return run_map(*args); }; });
}

}  // namespace snav::cli
