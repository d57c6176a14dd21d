// Stress campaigns of blocked-door replanning: how one run is judged, and what a campaign
// adds up to.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "snav/eval/suite_check.h"

namespace snav::eval {

/// A stressed run passes when it did not crash, touched nothing, saw no door closed that was
/// open, and ended Success when a route still existed with the doors that closed, NoRoute
/// when none did.
CaseVerdict stress_verdict(const nlohmann::json& result);

/// Over the results: success rate among runs where a route existed, NoRoute correctly and
/// wrongly declared, detection latency, replan time (and, for replans that found a path,
/// against a from-scratch plan of the same query),
/// detour ratio (median, p95, max), contacts, crashes and false detections.
nlohmann::json stress_summary(const std::vector<nlohmann::json>& results);

}  // namespace snav::eval
