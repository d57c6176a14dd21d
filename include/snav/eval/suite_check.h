// Checks one case's result JSON against its expectations: status, bounds, baseline.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "snav/eval/suite.h"

namespace snav::eval {

struct CaseVerdict {
  bool pass = true;
  std::string message;  // the first failed expectation: the metric, its value and the bound
};

/// The value at a dotted path (e.g. `cross_track_error_m.max`), or null when absent.
const nlohmann::json* metric_at(const nlohmann::json& result, const std::string& dotted);

/// Status must equal the expected one; each bound's metric must exist and lie within it;
/// with a baseline entry, every compared metric must be within its tolerance.
CaseVerdict check_case(const SuiteCase& c, const nlohmann::json& result,
                       const std::map<std::string, std::string>* baseline = nullptr);

}  // namespace snav::eval
