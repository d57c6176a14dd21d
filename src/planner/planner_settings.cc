#include "snav/planner/planner_settings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "snav/geometric/planner_registry.h"

namespace snav::planner {

const char* to_string(Mode m) {
  switch (m) {
    case Mode::Irrt:
      return "irrt";
    case Mode::SGraphs:
      return "sgraphs";
    case Mode::Sps:
      return "sps";
  }
  return "?";
}

const char* to_string(Schedule s) { return s == Schedule::Sequential ? "sequential" : "parallel"; }

Mode parse_mode(const std::string& s) {
  if (s == "irrt") return Mode::Irrt;
  if (s == "sgraphs") return Mode::SGraphs;
  if (s == "sps") return Mode::Sps;
  throw std::invalid_argument("unknown mode '" + s + "': use irrt, sgraphs or sps");
}

Schedule parse_schedule(const std::string& s) {
  if (s == "sequential") return Schedule::Sequential;
  if (s == "parallel") return Schedule::Parallel;
  throw std::invalid_argument("unknown schedule '" + s + "': use sequential or parallel");
}

geometric::Validity parse_irrt_validity(const std::string& s) {
  if (s == "sdf") return geometric::Validity::Sdf;
  if (s == "contours") return geometric::Validity::Region;
  throw std::invalid_argument("unknown irrt validity '" + s + "': use contours or sdf");
}

const char* irrt_validity_name(geometric::Validity v) {
  return v == geometric::Validity::Sdf ? "sdf" : "contours";
}

void PlannerSettings::validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("planner setting " + what);
  };
  geometric::check_planner_name(planner);
  if (iterations < 0 || iterations > kMaxIterations)
    fail("iterations = " + std::to_string(iterations) + ": must be in [0, " +
         std::to_string(kMaxIterations) + "]");
  if (iterations == 0 && !(std::isfinite(time_budget) && time_budget > 0 && time_budget <= 3600))
    fail("time_budget = " + std::to_string(time_budget) + " s: must be in (0, 3600]");
  if (!(std::isfinite(wall_limit) && wall_limit >= 0 && wall_limit <= 3600))
    fail("wall_limit = " + std::to_string(wall_limit) + " s: must be in [0, 3600]");
  if (!(std::isfinite(robot_radius) && robot_radius >= 0 && robot_radius <= 2))
    fail("robot_radius = " + std::to_string(robot_radius) + " m: must be in [0, 2]");
  if (threads < 0 || threads > 256)
    fail("threads = " + std::to_string(threads) + ": must be in [0, 256]");
  if (shorten_rounds < 0 || shorten_rounds > 1000)
    fail("shorten_rounds = " + std::to_string(shorten_rounds) + ": must be in [0, 1000]");
  if (!(std::isfinite(motion_resolution) && motion_resolution >= 0.001 && motion_resolution <= 0.5))
    fail("motion_resolution = " + std::to_string(motion_resolution) +
         " m: must be in [0.001, 0.5]");
  if (!(tighten_share >= 0 && tighten_share <= 0.5))
    fail("tighten_share = " + std::to_string(tighten_share) + ": must be in [0, 0.5]");
  tightening.validate();
  semantic.validate();
}

long scaled_iterations(long iterations, double effort) {
  if (iterations <= 0) return 0;
  return std::max(1L, std::lround(static_cast<double>(iterations) * effort));
}

geometric::GeometricProblem geometric_problem(const PlannerSettings& s, const map::Point& start,
                                              const map::Point& goal,
                                              const geometric::PlanningRegion& region,
                                              geometric::Validity validity, double budget,
                                              std::uint32_t seed) {
  geometric::GeometricProblem gp;
  gp.start = start;
  gp.goal = goal;
  gp.region = &region;
  gp.validity = validity;
  gp.radius = s.robot_radius;
  gp.planner = s.planner;
  gp.time_budget = budget;
  gp.iterations = s.iterations;
  gp.seed = seed;
  gp.motion_resolution = s.motion_resolution;
  gp.stop_when_straight = s.stop_when_straight;
  return gp;
}

}  // namespace snav::planner
