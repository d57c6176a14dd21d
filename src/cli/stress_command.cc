#include "cli/stress_command.h"

#include <memory>

#include "cli/exit_codes.h"
#include "cli/json_output.h"
#include "cli/slurm_options.h"
#include "snav/build_info.h"
#include "snav/harness/campaign_report.h"
#include "snav/harness/stress_campaign.h"

namespace snav::cli {
namespace {

struct StressArgs {
  StressArgs() { spec.robot = std::string(kSourceDir) + "/models/diffbot.urdf"; }
  harness::StressSpec spec;
  bool slurm = false, json = false;
  harness::SlurmOptions slurm_options;
};

int run_stress(const StressArgs& a) {
  harness::StressCampaign campaign(a.spec);  // refuses bad settings before anything runs
  if (a.slurm) {
    if (a.json)
      throw std::invalid_argument(
          "--json is for a campaign run here (fix: drop --json with --slurm)");
    return campaign.submit(a.slurm_options);
  }
  JsonOutput json(a.json);
  const harness::StressReport report = campaign.run();
  nlohmann::json doc = harness::campaign_document(a.spec.out, report.tally);
  doc["summary"] = report.summary;  // numbers, as summary.json has them
  json.print(doc);
  return exit_status(report.tally);
}

}  // namespace

void add_stress_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<StressArgs>();
  harness::StressSpec* a = &args->spec;
  CLI::App* cmd = app.add_subcommand(
      "stress", "Random queries with random door closures: detection, replanning, NoRoute");
  cmd->add_option("scene", a->scene, "Scene file")->required();
  cmd->add_option("--runs", a->runs, "Random runs")->capture_default_str();
  cmd->add_option("--closures", a->closures,
                  "Doors closed per run (on its route first), each as the robot comes near")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the queries and closures")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "Runs in parallel (0 = all cores)")->capture_default_str();
  cmd->add_option("--out", a->out, "Folder: results.jsonl, summary.json, junit.xml, report/")
      ->capture_default_str();
  cmd->add_option("--robot", a->robot, "URDF of a differential-drive robot")->capture_default_str();
  cmd->add_option("--mode", a->mode, "sgraphs or sps (irrt cannot replan)")->capture_default_str();
  cmd->add_option("--iterations", a->iterations, "Planner iterations per (sub)problem")
      ->capture_default_str();
  cmd->add_option("--near", a->near_min, "A door closes when the robot is this near, min m")
      ->capture_default_str();
  cmd->add_option("--near-max", a->near_max, "... max m")->capture_default_str();
  cmd->add_option("--rate", a->rate,
                  "Close the doors at random times instead, a Poisson process of this rate (1/s)")
      ->capture_default_str();
  cmd->add_option("--reopen-after", a->reopen_after, "With --rate: each door reopens S s later")
      ->capture_default_str();
  cmd->add_option("--max-time", a->max_time, "Simulated seconds per run")->capture_default_str();
  cmd->add_option("--replan-effort", a->replan_effort,
                  "A replan's share of the planner's iterations, in (0, 1]")
      ->capture_default_str();
  cmd->add_option("--render-worst", a->worst, "Videos of the K worst runs")->capture_default_str();
  cmd->add_flag("--resume", a->resume, "Run only the runs missing from --out");
  cmd->add_flag("--json", args->json,
                "Print the campaign (tally, summary, every result) as one JSON document on stdout");
  cmd->add_option("--shard", a->shard, "Run the slice I/N");
  cmd->add_flag("--slurm", args->slurm,
                "Submit to Slurm as a job array of --shards tasks and a finish job (as "
                "`snav regress --slurm`); follow it with `snav regress --status DIR`");
  add_slurm_options(*cmd, args->slurm_options);
  cmd->add_option("--merge-shards", a->merge_dir,
                  "Internal: join the shard folders DIR/<i> into --out (the finish job)")
      ->group("");
  cmd->callback([args, &run] { run = [args] { return run_stress(*args); }; });
}

}  // namespace snav::cli
