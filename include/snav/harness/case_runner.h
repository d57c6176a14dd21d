// What a case is and how it runs: plan with S-Nav, drive the plan in MuJoCo, measure it
// against the exact optimum, and report it. `snav run`, `snav demo`, regression suites and
// stress campaigns all run their cases here. Maps, robots, tracking bounds and optima are
// built once per file and shared, read-only, by the worker threads.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "snav/eval/case_result.h"
#include "snav/eval/suite.h"
#include "snav/geometric/exact_optimum.h"
#include "snav/map/global_map.h"
#include "snav/map/map_settings.h"
#include "snav/nav/replanning_navigator.h"
#include "snav/planner/path_planner.h"
#include "snav/planner/plan.h"
#include "snav/planner/planner_settings.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sim/controller.h"
#include "snav/sim/robot_model.h"
#include "snav/sim/rollout.h"
#include "snav/sim/run_observer.h"
#include "snav/sim/tracking_bound.h"

namespace snav::harness {

/// Where a building comes from: the scene file, an optional second file with its doorways
/// (raw ros2 dumps), and how the map is built from it.
struct SceneSource {
  std::string scene;
  std::string doorways;
  map::MapSettings map;
};

struct LoadedMap {
  sgraph::LoadedScene loaded;  // the scene and the loader's warnings
  map::GlobalMap map;
  double load_seconds = 0, build_seconds = 0;
};

/// Loads and reconstructs; throws sgraph::SceneError (or std::invalid_argument naming the
/// file) on refusal. Warnings are in `loaded.warnings`, for the caller to show.
LoadedMap load_map(const SceneSource& source);

/// One case: a building, a robot, a query, and how it is planned and driven.
struct CaseSpec {
  SceneSource scene;
  std::string robot;     // URDF path
  std::string from, to;  // x,y, a room id or a room name
  /// `robot_radius` is the least radius planned for (0: none); the radius kept is
  /// planning_radius() below.
  planner::PlannerSettings planner;
  /// The least clearance planned beyond the robot's footprint, m, in [0, kMaxMargin].
  double margin = sim::kDefaultMargin;
  static constexpr double kMaxMargin = 5.0;
  sim::RunSettings run;           // its wall height is the scene's
  std::vector<sgraph::Id> block;  // doorways cut from the semantic graph before planning
  bool replan = true;             // the robot watches doorways ahead with its lidar and replans
  /// A path to drive instead of an S-Nav plan (another planner's); its ends are the query's
  /// where `from` / `to` are empty, and must lie within kPathEndTolerance of them where not.
  /// Nothing replans it.
  std::vector<map::Point> path;
  std::string path_source;  // where `path` came from (a file), for messages
};

/// How far a given path's ends may lie from the query's start and goal, m.
inline constexpr double kPathEndTolerance = 0.25;

/// Makes the planner every case of a runner plans with instead of S-Nav, once per case.
using PlannerFactory =
    std::function<std::unique_ptr<planner::PathPlanner>(const map::GlobalMap& map)>;
/// Makes the controller every run of a runner drives with instead of RegulatedPurePursuit.
using ControllerFactory = std::function<std::unique_ptr<sim::Controller>()>;

/// The radius a robot's plans keep: its footprint plus the larger of `margin` and the
/// margin its measured tracking bound asks for, and at least `floor`.
double planning_radius(const sim::RobotModel& robot, const sim::TrackingBound& bound, double margin,
                       double floor);

/// The run status of a plan that cannot be driven (NoRoute, PlanFailed), or nullopt when it
/// can.
std::optional<sim::RunStatus> undrivable(const planner::Plan& plan);

/// What of a case is rendered for the report.
enum class RenderPolicy { None, Failures, All };
RenderPolicy parse_render_policy(const std::string& s);  // throws std::invalid_argument

/// Makes the observer of a run (the renderer) once the plan is known; null: none. The caller
/// may keep it, to read it after the run.
using ObserverFactory = std::function<std::shared_ptr<sim::RunObserver>(const map::GlobalMap& map,
                                                                        const planner::Plan& plan)>;

class CaseRunner {
 public:
  /// `navigation` configures the robot's door detection and replanning.
  explicit CaseRunner(const nav::NavigatorSettings& navigation = {}) : nav_(navigation) {}

  /// Every case plans with `make`'s planner instead of S-Nav (a case with a given path
  /// drives that). Another planner has no semantic layer: nothing replans, `block` is
  /// refused. An empty factory restores S-Nav.
  void set_planner(PlannerFactory make) { planner_ = std::move(make); }
  /// Every run drives with `make`'s controller; an empty factory restores the default.
  void set_controller(ControllerFactory make) { controller_ = std::move(make); }

  struct Outcome {
    planner::Plan plan;
    sim::RunResult run;
    double radius = 0;                       // the radius planned for
    std::vector<nav::Detection> detections;  // what the robot saw of closed doors
    std::vector<nav::Replan> replans;
    std::optional<double> optimum;  // the exact shortest length (unblocked queries)
    std::vector<map::Point> optimum_path;
    eval::CaseResult result;  // the run's result (no verdict yet)
  };

  /// Checks a case before anything runs (robot, endpoints, settings, a tracking speed the
  /// robot can reach); throws std::invalid_argument or sgraph::SceneError.
  void check(const CaseSpec& spec);

  /// Plans and drives one case (thread-safe). `observer`, when given, makes what watches the
  /// run (the renderer) without changing it.
  Outcome run(const CaseSpec& spec, const ObserverFactory& observer = {});

  /// The spec of a suite's case.
  CaseSpec spec(const eval::SuiteCase& c);

  /// Loads every scene and robot the cases name and checks each case against its map
  /// (endpoints, doorway ids), before anything runs; throws sgraph::SceneError naming the
  /// suite's file and the case's line.
  void prepare(const eval::Suite& suite, const std::vector<const eval::SuiteCase*>& cases);

  /// A suite's case, with its id and settings in the result.
  Outcome run(const eval::SuiteCase& c, const ObserverFactory& observer = {});

  /// Writes the case's media into `dir` (created): plan.svg always, and for a drivable plan
  /// summary.png and run.mp4 of the same run driven again with a renderer (rendering never
  /// changes a run). Returns the files written, by kind ("plan", "summary", "video").
  /// Rendering is serialised: one GL context at a time.
  std::map<std::string, std::string> render(const eval::SuiteCase& c, const Outcome& o,
                                            const std::string& dir);

  /// The scene as built for the cases (loaded once).
  const LoadedMap& scene(const SceneSource& source);
  const sim::RobotModel& robot(const std::string& path);
  /// The robot's tracking bound, measured once per robot file.
  const sim::TrackingBound& tracking(const std::string& path);

 private:
  /// The settings a case plans and drives with: its planner settings at the robot's
  /// planning radius (validated), its run settings with the scene's wall height.
  struct Settings {
    planner::PlannerSettings planner;
    sim::RunSettings run;
  };
  Settings settings(const CaseSpec& spec);
  const geometric::ExactOptimum& exact_optimum(const SceneSource& scene, double radius);

  /// The query's ends: `from`/`to`, or the given path's ends.
  std::pair<semantic::Endpoint, semantic::Endpoint> endpoints(const CaseSpec& spec);
  /// Throws std::invalid_argument when a given path starts where the robot cannot stand.
  void check_path_start(const CaseSpec& spec);

  nav::NavigatorSettings nav_;
  PlannerFactory planner_;
  ControllerFactory controller_;
  std::mutex mu_, render_mu_;
  std::map<std::string, std::unique_ptr<LoadedMap>> scenes_;
  struct Robot {
    sim::RobotModel model;
    std::optional<sim::TrackingBound> bound;
  };
  std::map<std::string, std::unique_ptr<Robot>> robots_;
  std::map<std::pair<std::string, double>, std::unique_ptr<geometric::ExactOptimum>> optima_;
};

}  // namespace snav::harness
