// `snav export SCENE --format sgraphs-echo|occupancy -o OUT`: the building written for
// other stacks, as S-Graphs' own messages or as a map_server occupancy map.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

/// Registers the subcommand; `run` is set to its action when it is chosen.
void add_export_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
