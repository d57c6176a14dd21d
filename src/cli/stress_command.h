// snav stress: random queries with random door closures, many times, in parallel.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_stress_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
