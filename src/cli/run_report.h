// A run's result as JSON: everything reproducible from the seed, wall times in their own block.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "snav/nav/replanning_navigator.h"
#include "snav/semantic/endpoint.h"
#include "snav/sim/rollout.h"
#include "snav/sim/tracking_bound.h"
#include "snav/planner/plan.h"

namespace snav::cli {

/// The run status of a plan that cannot be driven (NoRoute, PlanFailed), or nullopt when it
/// can.
std::optional<sim::RunStatus> undrivable(const planner::Plan& plan);

/// `deterministic` holds status, metrics, contacts and the plan's figures (byte-identical
/// for one seed on one machine with --iterations); `wall` holds real times.
/// The robot's measured tracking bound and the margin its plans kept.
nlohmann::json tracking_json(const sim::TrackingBound& bound);

nlohmann::json run_json(const planner::Plan& plan, const sim::RunResult& run,
                        const sim::RobotModel& robot);

/// Adds what the robot saw and did about closed doors ("perception": detections with their
/// latency and whether the door really was closed, replans, the door log), whether a route
/// existed with the doors shut at the end ("route_existed"), the detour against the optimum
/// had the closures been known ("detour"), and the replans' wall times under "wall".
void add_perception_json(nlohmann::json& j, const map::GlobalMap& map,
                         const semantic::Endpoint& from, const semantic::Endpoint& to,
                         double radius, const std::vector<sgraph::Id>& block, bool replan,
                         const std::vector<nav::Detection>& detections,
                         const std::vector<nav::Replan>& replans, const sim::RunResult& run);

}  // namespace snav::cli
