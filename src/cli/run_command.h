// `snav run SCENE --from A --to B [...]`: plan with S-Nav, then drive it in MuJoCo.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_run_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
