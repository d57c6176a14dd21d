// `snav map SCENE [--svg FILE] [--sdf] [--json]`: load, reconstruct, summarise, draw.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

/// Registers the subcommand; `run` is set to its action when it is chosen.
void add_map_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
