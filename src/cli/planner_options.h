// The planner options shared by `plan`, `bench` and later `run`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "snav/planner/planner_settings.h"

namespace snav::cli {

struct PlannerOptions {
  std::string mode = "sps", schedule = "sequential", edge_cost = "transit",
              irrt_validity = "contours";
  planner::PlannerSettings settings;
  const CLI::Option* time_option = nullptr;  // --time, to know whether it was given

  /// The settings with the textual options parsed; throws std::invalid_argument.
  planner::PlannerSettings resolve() const;
};

/// Adds --mode, --planner, --time, --iterations, --seed, --radius, --schedule, --threads,
/// --edge-cost, --door-penalty, --no-shorten.
void add_planner_options(CLI::App& cmd, PlannerOptions& o, bool with_mode = true);

}  // namespace snav::cli
