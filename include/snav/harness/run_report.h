// A run's result as JSON: everything reproducible from the seed, wall times in their own block.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "snav/eval/case_result.h"
#include "snav/nav/replanning_navigator.h"
#include "snav/semantic/endpoint.h"
#include "snav/sim/rollout.h"
#include "snav/sim/tracking_bound.h"
#include "snav/planner/plan.h"

namespace snav::harness {

/// The robot's measured tracking bound and the margin its plans kept.
nlohmann::json tracking_json(const sim::TrackingBound& bound);

/// The run's figures as a result holds them (eval::CaseResult::figures): times, lengths,
/// cross-track error, clearance, motion, the robot and the plan.
nlohmann::json run_figures(const planner::Plan& plan, const sim::RunResult& run,
                           const sim::RobotModel& robot);

/// Adds what the robot saw and did about closed doors (detections with their latency and
/// whether the door really was closed, replans, the door log), whether a route existed with
/// the doors shut at the end, the detour against the optimum had the closures been known,
/// and the replans' wall times.
void add_perception(eval::CaseResult& result, const map::GlobalMap& map,
                    const semantic::Endpoint& from, const semantic::Endpoint& to, double radius,
                    const std::vector<sgraph::Id>& block, bool replan,
                    const std::vector<nav::Detection>& detections,
                    const std::vector<nav::Replan>& replans, const sim::RunResult& run);

}  // namespace snav::harness
