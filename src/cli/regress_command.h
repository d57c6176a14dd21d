// `snav regress SUITE --out DIR [--jobs N] [--baseline FILE] [--resume] [--shard I/N]
// [--slurm]`: runs a regression suite into DIR (results, JUnit, the HTML report, baselines).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_regress_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
