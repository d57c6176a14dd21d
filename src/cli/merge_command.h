// snav merge: joins the results of a suite's shards into one campaign folder.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace snav::cli {

struct MergeArgs {
  std::string suite, out = "out/regress", baseline;
  std::vector<std::string> shards;  // folders, each with results.jsonl
  bool update_baseline = false;
};

/// Joins shard folders into `out` as a local run would have written it; cases without a
/// result are reported (junit errors, the report, exit 1). Refuses (exit 2) shards of
/// another suite or overlapping ones before `out` is written.
int merge_shards(const MergeArgs& a);

void add_merge_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
