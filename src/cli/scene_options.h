// The options every scene-reading subcommand shares, and the load + reconstruct step.
#pragma once

#include <CLI/CLI.hpp>

#include "snav/harness/case_runner.h"

namespace snav::cli {

using SceneOptions = harness::SceneSource;
using LoadedMap = harness::LoadedMap;

/// Adds SCENE, --doorways and --sdf-resolution to `cmd`.
void add_scene_options(CLI::App& cmd, SceneOptions& opts);

/// Prints the loader's warnings on stderr.
void print_warnings(const LoadedMap& loaded);

/// Loads and reconstructs; warnings go to stderr. Throws SceneError on refusal.
LoadedMap load_scene_map(const SceneOptions& opts);

}  // namespace snav::cli
