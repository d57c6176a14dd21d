// Runs a campaign's cases in parallel into DIR: one result line per finished case, appended
// durably; --resume semantics; progress on stderr; media of the cases the render policy
// picks. Shared by `snav regress` and `snav stress`, which differ only in how a result is
// judged.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/eval/baseline.h"
#include "snav/eval/suite.h"
#include "snav/eval/suite_check.h"
#include "snav/harness/case_runner.h"

namespace snav::harness {

struct CampaignRun {
  std::string out;  // DIR
  int jobs = 0;     // 0 = all cores
  bool resume = false;
  RenderPolicy render = RenderPolicy::Failures;
  /// Case id -> the digest of its inputs (eval::CaseFingerprinter), stored with its result:
  /// --resume keeps only results whose digest matches.
  std::map<std::string, std::string> fingerprints;
};

/// The campaign settings of `snav regress` (and of `snav merge`, which checks its shards).
nlohmann::json regress_settings();

/// The digests of `cases` for a campaign whose own settings are `settings`. Throws
/// os::InputFileError when a scene or robot file cannot be read.
std::map<std::string, std::string> fingerprint_cases(
    const std::vector<const eval::SuiteCase*>& cases, const nlohmann::json& settings);

/// Judges one result (adds what it likes to it, e.g. the baseline comparison).
using Judge = std::function<eval::CaseVerdict(const eval::SuiteCase&, eval::CaseResult&)>;

/// How `snav regress` (and `snav merge`) judge a result: the case's expected status and
/// bounds, and `baseline`'s values within the tolerances (shown, not enforced, while
/// `updating` rewrites it). The baseline must outlive the judge.
Judge regress_judge(const eval::Baseline& baseline, bool updating);

/// Judges `result` of `c` and records the verdict in it (`pass`, `failure`).
void record_verdict(const Judge& judge, const eval::SuiteCase& c, eval::CaseResult& result);

/// Whether `result` of case `id` was made from the inputs `fingerprints` holds for it (a case
/// without a fingerprint there matches nothing).
bool made_from(const eval::CaseResult& result,
               const std::map<std::string, std::string>& fingerprints, const std::string& id);

/// The cases of slice `shard` ("I/N", "" = all): those whose index mod N is I.
/// What a campaign writes in its folder (os::OutputFolder::writes): results, JUnit, the
/// report and its media, the Slurm files, and a stress campaign's summary.
std::vector<std::string> campaign_writes();

/// Every file a suite's campaign reads: the suite, and each case's scene, robot (with its
/// profile) and path file; what no output of the campaign may replace.
std::vector<std::string> suite_inputs(const eval::Suite& suite);

std::vector<const eval::SuiteCase*> shard_cases(const eval::Suite& suite, const std::string& shard);

/// Runs the `cases` not yet in DIR (all of them without `resume`) and returns every result
/// of `cases` that DIR now holds, by case id. With `resume`, a result made from other inputs
/// (its fingerprint differs) is run again, saying which, and a kept one is judged again (the
/// baseline may have moved; the verdict is never the old run's); DIR is refused
/// (std::invalid_argument, before it changes) when it holds results of cases not in `cases`, or
/// none of its results match: another suite wrote it. Throws when DIR's results cannot be written.
std::map<std::string, eval::CaseResult> run_campaign(
    const std::vector<const eval::SuiteCase*>& cases, CaseRunner& runner, const CampaignRun& run,
    const Judge& judge);

/// Renders `c` again into DIR/report/media/<case> and records the files in `result`.
void attach_media(CaseRunner& runner, const eval::SuiteCase& c, const CaseRunner::Outcome& o,
                  const std::string& out, eval::CaseResult& result);

}  // namespace snav::harness
