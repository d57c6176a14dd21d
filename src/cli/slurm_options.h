// The options of a Slurm campaign (`snav regress --slurm`, `snav stress --slurm`).
#pragma once

#include <CLI/CLI.hpp>

#include "snav/harness/slurm_campaign.h"

namespace snav::cli {

/// Adds --shards, --partition, --time-limit, --sbatch-arg and --retries to `cmd`.
void add_slurm_options(CLI::App& cmd, harness::SlurmOptions& options);

}  // namespace snav::cli
