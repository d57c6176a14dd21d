// `snav plan SCENE --from A --to B [...]`: one S-Nav query, with its optimum.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_plan_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
