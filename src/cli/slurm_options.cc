#include "cli/slurm_options.h"

namespace snav::cli {

void add_slurm_options(CLI::App& cmd, harness::SlurmOptions& o) {
  cmd.add_option("--shards", o.shards, "--slurm: array tasks")->capture_default_str();
  cmd.add_option("--partition", o.partition, "--slurm: sbatch --partition");
  cmd.add_option("--time-limit", o.time_limit, "--slurm: sbatch --time per task, e.g. 30:00");
  cmd.add_option("--sbatch-arg", o.sbatch_args,
                 "--slurm: one more sbatch argument, as it is (repeatable; --sbatch-arg=--qos=x)");
  cmd.add_option("--retries", o.retries, "--slurm: resubmissions of shards that did not complete")
      ->capture_default_str();
}

}  // namespace snav::cli
