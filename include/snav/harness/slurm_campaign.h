// A regression campaign on a Slurm cluster: one job array whose task i runs shard i/N of
// the suite into DIR/shards/<i> (with --resume), and a finish job that depends on the array
// (afterany). The finish job resubmits the shards that did not complete (a task that
// failed, was cancelled or timed out; preempted tasks are requeued by Slurm itself), up to
// a number of retries, and otherwise merges DIR/shards/* into DIR as a local run writes it.
// DIR/slurm/campaign.json records the campaign and every attempt's job ids.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace snav::harness {

/// What each shard runs: `snav <task_args> --out DIR/shards/<i> --shard <i>/N --resume
/// --jobs J`, and how the finish job merges the shards.
struct CampaignSpec {
  std::string kind;  // "regress" (merged by snav merge's logic) or "stress"
  std::string name, out;
  std::vector<std::string> task_args;   // e.g. {"regress", SUITE, "--render", "none"}
  std::vector<std::string> merge_args;  // stress: the finish job runs these + --merge-shards
  int jobs = 0;                         // per task; 0 = the CPUs Slurm gave the task
  // regress: the suite and baseline the merge uses
  std::string suite, baseline;
  bool update_baseline = false;
};

struct SlurmOptions {
  int shards = 4;
  std::string partition, time_limit;     // sbatch --partition, --time ("" = the cluster's default)
  std::vector<std::string> sbatch_args;  // passed to every sbatch as they are
  int retries = 2;                       // resubmissions of incomplete shards
  void validate() const;                 // throws std::invalid_argument
};

/// One submission: the job array of some shards and the finish job after it.
struct SlurmAttempt {
  std::string array_job, finish_job;
  std::vector<int> shards;
  double submitted_at = 0;  // epoch s when the array was handed to Slurm
};

/// DIR/slurm/campaign.json: the campaign as submitted, every attempt, and the merge.
struct SlurmCampaign {
  int schema_version = 1;
  CampaignSpec spec;  // `out` absolute
  int shards = 0, retries = 0;
  std::string snav;   // the binary every task runs
  std::string partition, time_limit;
  std::vector<std::string> sbatch_args;
  std::vector<SlurmAttempt> attempts;
  std::optional<int> merged_exit_status;  // set once merged
  int merged_attempts = 0;
  nlohmann::json to_json() const;
  /// Throws std::invalid_argument saying what is missing or of the wrong type.
  static SlurmCampaign from_json(const nlohmann::json& j);
};

/// Writes DIR/slurm/ (campaign.json, task.sh, finish.sh), submits the array and the finish
/// job, prints their ids and returns 0 without waiting. The suite must already be checked.
int submit_slurm_campaign(const CampaignSpec& spec, const SlurmOptions& options);

/// Run by the finish job: resubmits incomplete shards (a shard is complete when its task's
/// snav exited 0 or 1: every case ran) while retries last, else merges.
/// Returns the merge's exit status (0 all passed, 1 failures or missing cases), or 0 when it
/// resubmitted.
int finish_slurm_campaign(const std::string& dir);

/// Prints how far the campaign in DIR is: per shard its cases done, the jobs Slurm still
/// holds and their states, and whether the merge has been written. Returns 0.
int print_slurm_status(const std::string& dir, std::ostream& out);

}  // namespace snav::harness
