#include "cli/scene_options.h"

#include <chrono>
#include <iostream>
#include <stdexcept>

namespace snav::cli {

void add_scene_options(CLI::App& cmd, SceneOptions& opts) {
  cmd.add_option("scene", opts.scene,
                 "Scene file (RoomsData YAML/JSON, ros2 echo dump, or Graph dump)")
      ->required();
  cmd.add_option("--doorways", opts.doorways,
                 "Second file holding the doorways (for raw ros2 dumps)");
  cmd.add_option("--sdf-resolution", opts.map.sdf_resolution, "SDF cell size in metres")
      ->capture_default_str();
}

LoadedMap load_map(const SceneOptions& opts) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  sgraph::LoadedScene loaded = sgraph::load_scene(opts.scene, opts.doorways);
  const auto t1 = Clock::now();
  map::GlobalMap m = [&] {
    try {
      return map::GlobalMap::build(loaded.scene, opts.map);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(opts.scene + ": " + e.what());  // name the file
    }
  }();
  const auto t2 = Clock::now();
  for (const std::string& w : loaded.warnings) std::cerr << "warning: " << w << "\n";
  return {std::move(loaded), std::move(m), std::chrono::duration<double>(t1 - t0).count(),
          std::chrono::duration<double>(t2 - t1).count()};
}

}  // namespace snav::cli
