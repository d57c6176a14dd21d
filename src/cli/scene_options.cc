#include "cli/scene_options.h"

#include <iostream>

#include "cli/setting_flags.h"
#include "snav/sim/robot_profile.h"

namespace snav::cli {

void add_scene_options(CLI::App& cmd, SceneOptions& opts) {
  cmd.add_option("scene", opts.scene,
                 "Scene file (RoomsData YAML/JSON, ros2 echo dump, or Graph dump)")
      ->required();
  cmd.add_option("--doorways", opts.doorways,
                 "Second file holding the doorways (for raw ros2 dumps)");
  sets(cmd.add_option("--sdf-resolution", opts.map.sdf_resolution, "SDF cell size in metres"),
       {"map setting sdf_resolution"})
      ->capture_default_str();
}

std::vector<std::string> scene_inputs(const SceneOptions& opts) {
  std::vector<std::string> in = {opts.scene};
  if (!opts.doorways.empty()) in.push_back(opts.doorways);
  return in;
}

std::vector<std::string> robot_inputs(const std::string& urdf) {
  if (urdf.empty()) return {};
  return {urdf, sim::profile_path(urdf)};
}

void print_warnings(const LoadedMap& loaded) {
  for (const std::string& w : loaded.loaded.warnings) std::cerr << "warning: " << w << "\n";
}

LoadedMap load_scene_map(const SceneOptions& opts) {
  LoadedMap m = harness::load_map(opts);
  print_warnings(m);
  return m;
}

}  // namespace snav::cli
