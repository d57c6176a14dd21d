// Regression baselines: plain, diffable text, one line per case and metric,
//   <case> <metric> <value>
// sorted, with no times or hosts in it, so that `git diff` of a rewritten baseline shows
// exactly the behaviour that changed.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/eval/case_result.h"
#include "snav/eval/suite.h"

namespace snav::eval {

/// Case id -> metric -> value as written (a number, or a status name).
using Baseline = std::map<std::string, std::map<std::string, std::string>>;

/// Reads a baseline file; throws sgraph::SceneError naming the file and line of a bad line.
Baseline read_baseline(const std::string& path);

/// The metrics a case records: `status` and every metric its tolerances name.
std::vector<std::string> baseline_metrics(const SuiteCase& c);

/// The baseline lines of one case's result (metrics the result lacks are left out).
std::map<std::string, std::string> baseline_entry(const SuiteCase& c, const CaseResult& result);

/// The whole file's text: a header naming the suite, then the sorted lines.
std::string baseline_text(const std::string& suite_name, const Baseline& b);

/// Compares a result with its case's baseline entry, metric by metric, within the case's
/// tolerances (status must be equal).
std::vector<MetricDelta> compare_to_baseline(const SuiteCase& c, const CaseResult& result,
                                             const std::map<std::string, std::string>& entry);

}  // namespace snav::eval
