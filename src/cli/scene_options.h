// The options every scene-reading subcommand shares, and the load + reconstruct step.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"

namespace snav::cli {

struct SceneOptions {
  std::string scene;
  std::string doorways;  // optional second file with the doorways
  map::MapSettings map;
};

/// Adds SCENE, --doorways and --sdf-resolution to `cmd`.
void add_scene_options(CLI::App& cmd, SceneOptions& opts);

struct LoadedMap {
  sgraph::LoadedScene loaded;
  map::GlobalMap map;
  double load_seconds = 0, build_seconds = 0;
};

/// Loads and reconstructs; warnings go to stderr. Throws SceneError on refusal.
LoadedMap load_map(const SceneOptions& opts);

}  // namespace snav::cli
