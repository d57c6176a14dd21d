// `snav grid --rows R --cols C [--seed N] ... -o SCENE`: writes a grid building scene.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

/// Registers the subcommand; `run` is set to its action when it is chosen.
void add_grid_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
