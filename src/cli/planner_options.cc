#include "cli/planner_options.h"

#include <cmath>
#include <stdexcept>

#include "cli/setting_flags.h"

namespace snav::cli {

planner::PlannerSettings PlannerOptions::resolve() const {
  planner::PlannerSettings s = settings;
  s.mode = planner::parse_mode(mode);
  s.schedule = planner::parse_schedule(schedule);
  s.irrt_validity = planner::parse_irrt_validity(irrt_validity);
  // A time given is a wall-clock bound whatever else is set.
  if (s.iterations > 0 && time_option && time_option->count() > 0) {
    if (!(std::isfinite(s.time_budget) && s.time_budget > 0 && s.time_budget <= 3600))
      throw std::invalid_argument("planner setting time_budget = " + std::to_string(s.time_budget) +
                                  " s: must be in (0, 3600]");
    s.wall_limit = s.time_budget;
  }
  if (edge_cost == "euclidean") {
    s.semantic.edge_cost = semantic::EdgeCost::Euclidean;
  } else if (edge_cost == "squared") {
    s.semantic.edge_cost = semantic::EdgeCost::Squared;
  } else if (edge_cost == "transit") {
    s.semantic.edge_cost = semantic::EdgeCost::Transit;
  } else {
    throw std::invalid_argument("unknown --edge-cost '" + edge_cost +
                                "': use euclidean, squared or transit");
  }
  s.validate();
  return s;
}

void add_planner_options(CLI::App& cmd, PlannerOptions& o, bool with_mode) {
  if (with_mode) cmd.add_option("--mode", o.mode, "irrt, sgraphs or sps")->capture_default_str();
  cmd.add_option("--planner", o.settings.planner,
                 "OMPL planner: informedrrtstar, rrtstar, rrtconnect, bitstar, prmstar")
      ->capture_default_str();
  o.time_option = sets(cmd.add_option("--time", o.settings.time_budget,
                                      "Planning budget per query, seconds (with --iterations: the "
                                      "query's wall-clock bound as well)"),
                       {"planner setting time_budget"})
                      ->capture_default_str();
  sets(cmd.add_option(
           "--iterations", o.settings.iterations,
           "Stop each geometric problem after N iterations instead of a time (reproducible)"),
       {"planner setting iterations"})
      ->capture_default_str();
  cmd.add_option("--seed", o.settings.seed, "Random seed")->capture_default_str();
  sets(cmd.add_option("--radius", o.settings.robot_radius, "Robot radius, metres"),
       {"planner setting robot_radius"})
      ->capture_default_str();
  cmd.add_option("--schedule", o.schedule, "Subproblems: sequential or parallel")
      ->capture_default_str();
  cmd.add_option("--irrt-validity", o.irrt_validity,
                 "irrt's validity test: contours (exact, every room and doorway) or sdf (the "
                 "SDF, motions checked every 2 cm)")
      ->capture_default_str();
  sets(cmd.add_option("--threads", o.settings.threads,
                      "Parallel schedule's threads (0 = all cores)"),
       {"planner setting threads"})
      ->capture_default_str();
  cmd.add_option("--edge-cost", o.edge_cost,
                 "Semantic edge cost: euclidean or squared (Eq. 1, room centres), or transit "
                 "(doorway to doorway)")
      ->capture_default_str();
  sets(cmd.add_option("--door-penalty", o.settings.semantic.doorway_penalty, "Doorway penalty p_d")
           ->capture_default_str(),
       {"semantic setting doorway_penalty"});
  cmd.add_flag("!--no-shorten", o.settings.shorten,
               "Keep the joined path as the subproblems gave it");
  cmd.add_flag("!--centre-goals", o.settings.doorway_goals,
               "sps: end every subproblem at its doorway's centre (the paper's version) instead "
               "of anywhere on the doorway's opening");
  cmd.add_flag("!--no-tighten", o.settings.tighten,
               "Shortcutting only: skip the final optimisation that pulls the path taut around "
               "the corners it turns at");
  cmd.add_flag("!--full-budget", o.settings.stop_when_straight,
               "Spend every budget to the end, even once a path is the straight line (the paper's "
               "protocol)");
  cmd.add_flag(
      "!--equal-split", o.settings.carry_budget,
      "Sequential schedule: split the budget equally up front (the paper's protocol) instead of "
      "handing unused time to later subproblems");
}

}  // namespace snav::cli
