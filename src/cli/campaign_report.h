// The files a regression campaign leaves in its folder, written the same way by a local
// run, a shard and a merge of shards: results.jsonl in suite order, junit.xml,
// report/index.html, and (on request) the rewritten baseline.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/eval/suite.h"

namespace snav::cli {

struct CampaignOutput {
  std::string out;       // DIR
  std::string baseline;  // baseline file ("" = none)
  bool update_baseline = false;
  std::vector<std::pair<std::string, std::string>> summary;  // extra rows for the report
};

/// Writes the campaign's files for `cases` (the suite's cases this run is answerable for)
/// from `results` (by case id), prints the summary line and returns the exit status:
/// 0 all passed, 1 a failure or a missing case.
int finish_campaign(const eval::Suite& suite, const std::vector<const eval::SuiteCase*>& cases,
                    const std::map<std::string, nlohmann::json>& results,
                    const CampaignOutput& output);

/// The folder of a case's media under report/ (case ids may hold '/').
std::string media_folder(const std::string& case_id);

}  // namespace snav::cli
