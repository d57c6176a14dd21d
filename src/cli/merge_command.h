// snav merge: joins the results of a suite's shards into one campaign folder.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_merge_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
