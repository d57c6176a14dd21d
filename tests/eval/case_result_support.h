// Results for the eval tests, written as the JSON lines a campaign holds.
#pragma once

#include <nlohmann/json.hpp>

#include "snav/eval/case_result.h"

namespace snav::test {

/// The result of a document; a case id and a verdict are added where it has none.
inline eval::CaseResult result_of(nlohmann::json j) {
  if (!j.contains("case")) j["case"] = "c";
  if (!j.contains("pass")) j["pass"] = false;
  if (!j.contains("status")) j["status"] = "Success";
  return eval::CaseResult::from_json(j);
}

}  // namespace snav::test
