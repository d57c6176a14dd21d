// `snav regress SUITE --out DIR [--jobs N] [--resume] [--shard I/N]`: runs a regression
// suite (issue 6, first slice: results, JUnit, resume and shards; no HTML report or
// baselines yet).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_regress_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
