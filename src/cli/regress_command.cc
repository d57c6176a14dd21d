#include "cli/regress_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/json_output.h"
#include "cli/slurm_options.h"
#include "snav/eval/baseline.h"
#include "snav/eval/suite.h"
#include "snav/eval/suite_check.h"
#include "snav/harness/campaign_report.h"
#include "snav/harness/campaign_runner.h"
#include "snav/harness/case_runner.h"
#include "snav/harness/jobs.h"

namespace snav::cli {
namespace {

struct RegressArgs {
  harness::RegressJob job;
  bool slurm = false, json = false;
  harness::SlurmOptions slurm_options;
  std::string status_dir, finish_dir;
};

int run_regress(const RegressArgs& a) {
  if (a.json && (a.slurm || !a.status_dir.empty() || !a.finish_dir.empty()))
    throw std::invalid_argument(
        "--json is for a campaign run here (fix: drop --json; a Slurm campaign's results are in "
        "DIR/results.jsonl once its finish job has run)");
  if (!a.status_dir.empty()) return harness::print_slurm_status(a.status_dir, std::cout);
  if (!a.finish_dir.empty()) return harness::finish_slurm_campaign(a.finish_dir);
  const harness::RegressJob& job = a.job;
  if (job.suite.empty()) throw std::invalid_argument("regress: give a SUITE (or --status DIR)");
  if (a.slurm) {
    const eval::Suite suite = harness::check_regress_job(job);  // before anything is sent
    if (!job.shard.empty() || job.resume)
      throw std::invalid_argument(
          "--slurm makes its own shards and resumes them: drop --shard "
          "and --resume");
    harness::CampaignSpec spec;
    spec.kind = "regress";
    spec.name = suite.name;
    spec.out = job.out;
    spec.suite = std::filesystem::absolute(job.suite).lexically_normal().string();
    spec.baseline = job.baseline.empty()
                        ? ""
                        : std::filesystem::absolute(job.baseline).lexically_normal().string();
    spec.update_baseline = job.update_baseline;
    spec.jobs = job.jobs;
    spec.task_args = {"regress", spec.suite, "--render", job.render};
    // While the baseline is rewritten the shards do not judge by it; the merge rewrites it.
    if (!spec.baseline.empty() && !job.update_baseline)
      spec.task_args.insert(spec.task_args.end(), {"--baseline", spec.baseline});
    return harness::submit_slurm_campaign(spec, a.slurm_options);
  }
  JsonOutput json(a.json);
  const harness::RegressJobResult r = harness::run_regress_job(job);
  json.print(r.document);
  return exit_status(r.tally);
}

}  // namespace

void add_regress_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<RegressArgs>();
  harness::RegressJob* a = &args->job;
  CLI::App* cmd = app.add_subcommand(
      "regress", "Run a regression suite into --out: results.jsonl, junit.xml, report/");
  cmd->add_option("suite", a->suite, "Suite file (YAML)");
  cmd->add_option("--out", a->out, "Folder for everything the run makes")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "Cases run in parallel (0 = all cores)")
      ->capture_default_str();
  cmd->add_option("--baseline", a->baseline, "Baseline file: metrics must stay within tolerance");
  cmd->add_flag("--update-baseline", a->update_baseline,
                "Rewrite --baseline from this run (its old values are shown, not enforced)");
  cmd->add_option("--render", a->render, "Media for the report: failures, all or none")
      ->capture_default_str();
  cmd->add_flag("--resume", a->resume, "Run only the cases missing from --out");
  cmd->add_flag("--json", args->json,
                "Print the campaign (tally, files, medians by mode, every result) as one JSON "
                "document on stdout; progress goes to stderr");
  cmd->add_option("--shard", a->shard, "Run the slice I/N (cases whose index mod N is I)");
  cmd->add_flag("--slurm", args->slurm,
                "Submit the suite to Slurm as a job array of --shards tasks and a finish job "
                "(which resubmits incomplete shards, then merges into --out); returns at once");
  add_slurm_options(*cmd, args->slurm_options);
  cmd->add_option("--status", args->status_dir,
                  "How far the Slurm campaign in DIR is (from Slurm and the shard results)");
  cmd->add_option("--slurm-finish", args->finish_dir, "Internal: run by the campaign's finish job")
      ->group("");
  cmd->callback([args, &run] { run = [args] { return run_regress(*args); }; });
}

}  // namespace snav::cli
