// `snav bench SCENE [...]`: the paper's evaluation of the three modes on random queries.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_bench_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
