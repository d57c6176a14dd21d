// `snav demo [--out DIR]`: the main job on the bundled default scene.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_demo_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
