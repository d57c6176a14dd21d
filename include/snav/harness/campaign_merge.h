// Joining the shard folders of one campaign (`--shard I/N` runs, a Slurm job array) into
// one: every result is checked to belong to the campaign, to be made from its inputs and to
// come from one shard only, before anything is written.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/eval/case_result.h"
#include "snav/eval/suite.h"
#include "snav/harness/campaign_report.h"

namespace snav::harness {

/// The results of a campaign's shard folders, and the folder each came from.
struct ShardResults {
  std::map<std::string, eval::CaseResult> results;  // by case id
  std::map<std::string, std::string> source;      // case id -> its shard folder
};

/// Reads DIR/results.jsonl of every folder in `dirs` (a folder without one is refused).
/// Refused with sgraph::SceneError naming the file and the case: a result of a case not in
/// `cases`, one made from other inputs than `fingerprints` holds for it, one found in two
/// folders. `suite_name` names the campaign in messages.
ShardResults read_shard_results(const std::vector<const eval::SuiteCase*>& cases,
                                const std::vector<std::string>& dirs,
                                const std::map<std::string, std::string>& fingerprints,
                                const std::string& suite_name);

/// `snav merge`: the shards of a regression suite joined into `out` as a local run writes it.
struct MergeSpec {
  std::string suite, out = "out/regress", baseline;
  std::vector<std::string> shards;  // folders, each with results.jsonl
  bool update_baseline = false;
};

/// Joins the shards into `out`; every result is judged again by the suite (and --baseline):
/// a shard's pass is never taken on trust. Cases without a result are reported (junit, the
/// report, the tally). Refuses before `out` is written.
CampaignTally merge_shards(const MergeSpec& spec);

}  // namespace snav::harness
