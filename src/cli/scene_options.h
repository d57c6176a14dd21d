// The options every scene-reading subcommand shares, and the load + reconstruct step.
#pragma once

#include <CLI/CLI.hpp>

#include "snav/harness/case_runner.h"

namespace snav::cli {

using SceneOptions = harness::SceneSource;
using LoadedMap = harness::LoadedMap;

/// Adds SCENE, --doorways and --sdf-resolution to `cmd`.
void add_scene_options(CLI::App& cmd, SceneOptions& opts);

/// The files the options name (the scene, its doorways file): a command's inputs.
std::vector<std::string> scene_inputs(const SceneOptions& opts);

/// The files a robot's URDF brings: itself and its profile (read when it exists).
std::vector<std::string> robot_inputs(const std::string& urdf);

/// Prints the loader's warnings on stderr.
void print_warnings(const LoadedMap& loaded);

/// Loads and reconstructs; warnings go to stderr. Throws SceneError on refusal.
LoadedMap load_scene_map(const SceneOptions& opts);

}  // namespace snav::cli
