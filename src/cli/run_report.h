// A run's result as JSON: everything reproducible from the seed, wall times in their own block.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "sim/rollout.h"
#include "snav/plan.h"

namespace snav::cli {

/// The run status of a plan that cannot be driven (NoRoute, PlanFailed), or nullopt when it
/// can.
std::optional<sim::RunStatus> undrivable(const snav::Plan& plan);

/// `deterministic` holds status, metrics, contacts and the plan's figures (byte-identical
/// for one seed on one machine with --iterations); `wall` holds real times.
nlohmann::json run_json(const snav::Plan& plan, const sim::RunResult& run,
                        const sim::RobotModel& robot);

}  // namespace snav::cli
