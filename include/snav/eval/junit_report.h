// JUnit XML of a regression campaign, for CI dashboards: one testcase per case, a failure
// message naming the metric, its value and the bound.
#pragma once

#include <nlohmann/json.hpp>

#include "snav/eval/case_result.h"
#include <string>
#include <vector>

namespace snav::eval {

/// `results` in suite order (each with "case", "pass", "failure" and "wall"); `missing`
/// cases (never run, or lost shards) are reported as errors, not hidden.
std::string junit_xml(const std::string& suite_name, const std::vector<CaseResult>& results,
                      const std::vector<std::string>& missing = {});

}  // namespace snav::eval
