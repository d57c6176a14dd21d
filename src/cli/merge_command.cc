#include "cli/merge_command.h"

#include <memory>

#include "cli/exit_codes.h"
#include "cli/json_output.h"
#include "snav/harness/campaign_merge.h"
#include "snav/harness/campaign_report.h"

namespace snav::cli {

void add_merge_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<harness::MergeSpec>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "merge", "Join shard folders of `snav regress --shard` into one campaign folder");
  cmd->add_option("suite", a->suite, "The suite the shards ran")->required();
  cmd->add_option("shards", a->shards, "Shard folders (each with results.jsonl)")->required();
  cmd->add_option("--out", a->out, "Merged folder: results.jsonl, junit.xml, report/")
      ->capture_default_str();
  cmd->add_option("--baseline", a->baseline, "Baseline file named in the report");
  cmd->add_flag("--update-baseline", a->update_baseline, "Rewrite --baseline from the merge");
  cmd->add_flag("--json", *json, "Print the merged campaign as one JSON document on stdout");
  cmd->callback([a, json, &run] {
    run = [a, json] {
      JsonOutput out(*json);
      const harness::CampaignTally tally = harness::merge_shards(*a);
      out.print(harness::campaign_document(a->out, tally));
      return exit_status(tally);
    };
  });
}

}  // namespace snav::cli
