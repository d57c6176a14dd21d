// The files a regression campaign leaves in its folder, written the same way by a local
// run, a shard and a merge of shards: results.jsonl in suite order, junit.xml,
// report/index.html, and (on request) the rewritten baseline.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/eval/case_result.h"
#include "snav/eval/suite.h"

namespace snav::harness {

struct CampaignOutput {
  std::string out;       // DIR
  std::string baseline;  // baseline file ("" = none)
  bool update_baseline = false;
  std::vector<std::pair<std::string, std::string>> summary;  // extra rows for the report
};

/// What a campaign came to.
struct CampaignTally {
  std::size_t passed = 0, failed = 0, missing = 0;
  bool clean() const { return failed == 0 && missing == 0; }
};

/// Writes the campaign's files for `cases` (the suite's cases this run is answerable for)
/// from `results` (by case id), prints the summary line and returns the tally.
CampaignTally finish_campaign(const eval::Suite& suite, const std::vector<const eval::SuiteCase*>& cases,
                    const std::map<std::string, eval::CaseResult>& results,
                    const CampaignOutput& output);

/// What `snav regress|merge|stress --json` prints for the campaign in `out`: the tally, its
/// files, the medians by mode of the field's metrics (BARN score, time to goal, jerk,
/// closest approach) and every case's result as results.jsonl holds it (suite order).
nlohmann::json campaign_document(const std::string& out, const CampaignTally& tally);

/// The folder of a case's media under report/ (case ids may hold '/').
std::string media_folder(const std::string& case_id);

}  // namespace snav::harness
