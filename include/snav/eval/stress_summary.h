// Stress campaigns of blocked-door replanning: how one run is judged, and what a campaign
// adds up to.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

#include "snav/eval/case_result.h"
#include "snav/eval/suite_check.h"

namespace snav::eval {

/// A stressed run passes when it did not crash, touched nothing, saw no door closed that was
/// open, and ended Success when a route still existed with the doors that closed, NoRoute
/// when none did.
CaseVerdict stress_verdict(const CaseResult& result);

/// Median, 95th percentile and maximum of a sample (n = 0: none of them).
struct SampleStats {
  std::size_t n = 0;
  double median = 0, p95 = 0, max = 0;
  nlohmann::json to_json() const;
};

/// What a campaign adds up to: success rate among runs where a route existed, NoRoute
/// correctly and wrongly declared, detection latency, replan time (and, for replans that found
/// a path, against a from-scratch plan of the same query), detour ratio, contacts, crashes
/// and false detections.
struct StressSummary {
  std::size_t runs = 0, passed = 0, route_existed = 0, no_route_runs = 0, no_route_declared = 0,
              no_route_declared_wrongly = 0, crashes = 0, contacts = 0, runs_with_contacts = 0,
              false_detections = 0, replans = 0, subproblems_solved = 0, subproblems_reused = 0;
  double success_when_route_existed = 1.0;
  SampleStats detection_latency_s, replan_s, replan_from_scratch_s, replan_over_scratch,
      replan_length_over_scratch, detour_ratio;
  nlohmann::json to_json() const;
};

StressSummary stress_summary(const std::vector<CaseResult>& results);

}  // namespace snav::eval
