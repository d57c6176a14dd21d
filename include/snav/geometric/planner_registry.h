// OMPL geometric planners by name, each with its random generator seeded from the run's seed
// so that an iteration-bounded run is reproducible.
#pragma once

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace snav::geometric {

/// Names accepted by make_planner: rrtconnect, rrtstar, informedrrtstar, bitstar, prmstar.
const std::vector<std::string>& planner_names();

/// Throws std::invalid_argument naming the accepted names when `name` is not one.
void check_planner_name(const std::string& name);

/// A planner for `si`. Throws std::invalid_argument naming the accepted names.
ompl::base::PlannerPtr make_planner(const std::string& name,
                                    const ompl::base::SpaceInformationPtr& si, std::uint32_t seed);

/// Seeds OMPL's global generator once per process, before any RNG exists (OMPL 1.5.2
/// ignores later calls), and quietens OMPL's informational logging.
void init_ompl(std::uint32_t process_seed = 1);

}  // namespace snav::geometric
