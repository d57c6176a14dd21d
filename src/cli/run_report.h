// A run's result as JSON: everything reproducible from the seed, wall times in their own block.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/rollout.h"
#include "snav/plan.h"

namespace snav::cli {

/// `deterministic` holds status, metrics, contacts and the plan's figures (byte-identical
/// for one seed on one machine with --iterations); `wall` holds real times.
nlohmann::json run_json(const snav::Plan& plan, const sim::RunResult& run,
                        const sim::RobotModel& robot);

}  // namespace snav::cli
