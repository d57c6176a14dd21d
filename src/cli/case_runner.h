// Runs regression cases: plans with S-Nav, drives the plan in MuJoCo, measures it against
// the exact optimum, and renders what a report shows of a case. Maps, robots and optima
// are built once per file and shared, read-only, by the worker threads.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "snav/eval/suite.h"
#include "snav/geometric/exact_optimum.h"
#include "snav/map/global_map.h"
#include "snav/nav/replanning_navigator.h"
#include "snav/semantic/endpoint.h"
#include "snav/sim/robot_model.h"
#include "snav/sim/rollout.h"
#include "snav/sim/tracking_bound.h"
#include "snav/planner/plan.h"
#include "snav/planner/planner_settings.h"

namespace snav::cli {

/// What of a case is rendered for the report.
enum class RenderPolicy { None, Failures, All };
RenderPolicy parse_render_policy(const std::string& s);  // throws std::invalid_argument

class CaseRunner {
 public:
  /// `navigation` configures the robot's door detection and replanning.
  explicit CaseRunner(const nav::NavigatorSettings& navigation = {}) : nav_(navigation) {}

  struct Outcome {
    planner::Plan plan;
    sim::RunResult run;
    nlohmann::json json;  // the run's result document (no verdict yet)
  };

  /// Loads every scene and robot the cases name and checks each case against its map
  /// (endpoints, doorway ids), before anything runs; throws sgraph::SceneError naming the
  /// suite's file and the case's line.
  void prepare(const eval::Suite& suite, const std::vector<const eval::SuiteCase*>& cases);

  /// Plans and drives one case (thread-safe); with `replan` the robot watches the doorways
  /// ahead with its lidar and mends its plan (nav::ReplanningNavigator). `observer` sees the
  /// run (the renderer) without changing it.
  Outcome run(const eval::SuiteCase& c, sim::RunObserver* observer = nullptr);

  /// Writes the case's media into `dir` (created): plan.svg always, and for a drivable plan
  /// summary.png and run.mp4 of the same run driven again with a renderer (rendering never
  /// changes a run). Returns the files written, by kind ("plan", "summary", "video").
  /// Rendering is serialised: one GL context at a time.
  std::map<std::string, std::string> render(const eval::SuiteCase& c, const Outcome& o,
                                            const std::string& dir);

 private:
  struct Scene {
    map::GlobalMap map;
    double wall_height;
  };
  const Scene& scene(const std::string& path);
  const sim::RobotModel& robot(const std::string& path);
  /// The robot's tracking bound (measured once per robot file), and the radius its plans
  /// keep: the footprint plus the margin that follows from the bound.
  const sim::TrackingBound& tracking(const std::string& path);
  double planning_radius(const std::string& path);
  const geometric::ExactOptimum& exact_optimum(const std::string& scene, double radius);
  sim::RunSettings run_settings(const eval::SuiteCase& c);
  planner::PlannerSettings planner_settings(const eval::SuiteCase& c);

  nav::NavigatorSettings nav_;
  std::mutex mu_, render_mu_;
  std::map<std::string, std::unique_ptr<Scene>> scenes_;
  struct Robot {
    sim::RobotModel model;
    std::optional<sim::TrackingBound> bound;
  };
  std::map<std::string, std::unique_ptr<Robot>> robots_;
  std::map<std::pair<std::string, double>, std::unique_ptr<geometric::ExactOptimum>> optima_;
};

}  // namespace snav::cli
