// Checks one case's result JSON against its expectations: status, bounds, baseline.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "snav/eval/case_result.h"
#include "snav/eval/suite.h"

namespace snav::eval {

struct CaseVerdict {
  bool pass = true;
  std::string message;  // the first failed expectation: the metric, its value and the bound
};

/// Status must equal the expected one; each bound's metric must exist and lie within it;
/// with a baseline entry, every compared metric must be within its tolerance.
CaseVerdict check_case(const SuiteCase& c, const CaseResult& result,
                       const std::map<std::string, std::string>* baseline = nullptr);

}  // namespace snav::eval
