// Checks one case's result JSON against its expectations.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "eval/suite.h"

namespace snav::eval {

struct CaseVerdict {
  bool pass = true;
  std::string message;  // the first failed expectation: the metric, its value and the bound
};

/// Status must equal the expected one; each bound's metric (a dotted path, e.g.
/// `cross_track_error_m.max`) must exist and lie within it.
CaseVerdict check_case(const SuiteCase& c, const nlohmann::json& result);

}  // namespace snav::eval
