// `snav import SOURCE -o SCENE`: a BIM walls JSON, an iS-Graphs CSV or a map_server
// occupancy map turned into a scene, with a drawing over the source to check it by.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

/// Registers the subcommand; `run` is set to its action when it is chosen.
void add_import_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
