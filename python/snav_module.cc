// The Python module `snav`: the jobs of `snav map`, `plan`, `run`, `bench` and `regress` as
// functions that return the documents the CLI prints with --json, as dicts.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "snav/build_info.h"
#include "snav/eval/baseline.h"
#include "snav/eval/suite.h"
#include "snav/harness/campaign_report.h"
#include "snav/harness/campaign_runner.h"
#include "snav/harness/case_runner.h"
#include "snav/planner/path_file.h"
#include "snav/harness/jobs.h"
#include "snav/harness/map_summary.h"
#include "snav/sgraph/scene_error.h"

namespace py = pybind11;
using nlohmann::json;

namespace {

// Through Python's own json module: every JSON value maps to exactly one Python value, and
// the CLI's documents and these dicts compare equal after json.loads.
py::object to_python(const json& j) {
  // Not cached in a static: that would be destroyed after the interpreter has gone.
  return py::module_::import("json").attr("loads")(j.dump());
}

snav::harness::SceneSource scene_source(const std::string& scene, const std::string& doorways,
                                        std::optional<double> sdf_resolution) {
  snav::harness::SceneSource s;
  s.scene = scene;
  s.doorways = doorways;
  if (sdf_resolution) s.map.sdf_resolution = *sdf_resolution;
  return s;
}

// What `snav`'s planner options make of --mode, --planner, --time, --iterations, --seed,
// --radius and --schedule; `time` given with `iterations` bounds the query's wall time too.
snav::planner::PlannerSettings planner_settings(const std::string& mode, long iterations,
                                                std::uint32_t seed, double radius,
                                                std::optional<double> time,
                                                const std::string& planner,
                                                const std::string& schedule) {
  snav::planner::PlannerSettings s;
  s.mode = snav::planner::parse_mode(mode);
  s.schedule = snav::planner::parse_schedule(schedule);
  s.planner = planner;
  s.iterations = iterations;
  s.seed = seed;
  s.robot_radius = radius;
  if (time) {
    s.time_budget = *time;
    if (iterations > 0) s.wall_limit = *time;
  }
  s.validate();
  return s;
}

py::dict load_scene(const std::string& path, const std::string& doorways,
                    std::optional<double> sdf_resolution) {
  json j;
  {
    py::gil_scoped_release release;
    j = snav::harness::map_document(
        snav::harness::load_map(scene_source(path, doorways, sdf_resolution)));
  }
  return to_python(j);
}

py::dict plan(const std::string& scene, const std::string& start, const std::string& goal,
              const std::string& mode, long iterations, std::uint32_t seed, double radius,
              std::optional<double> time, const std::string& planner, const std::string& schedule,
              const std::vector<long>& block, const std::vector<long>& avoid, bool optimum,
              const std::string& doorways) {
  snav::harness::PlanJob job;
  job.from = start;
  job.to = goal;
  job.settings = planner_settings(mode, iterations, seed, radius, time, planner, schedule);
  job.block.assign(block.begin(), block.end());
  job.avoid.assign(avoid.begin(), avoid.end());
  job.optimum = optimum;
  json j;
  {
    py::gil_scoped_release release;
    const snav::harness::LoadedMap lm =
        snav::harness::load_map(scene_source(scene, doorways, std::nullopt));
    j = snav::harness::plan_document(lm.map, job, snav::harness::run_plan_job(lm.map, job), scene);
  }
  return to_python(j);
}

// A door event as a suite writes it: {"id": 106, "close_within": 2.5} or close_at, open_at,
// open_within.
std::vector<snav::sim::DoorEvent> door_events(
    const std::vector<std::map<std::string, double>>& doors) {
  std::vector<snav::sim::DoorEvent> out;
  for (const auto& d : doors) {
    const auto id = d.find("id");
    if (id == d.end() || d.size() != 2)
      throw std::invalid_argument(
          "a door event is {'id': ID, KEY: VALUE} with KEY one of close_at, close_within, "
          "open_at, open_within");
    for (const auto& [key, value] : d) {
      if (key == "id") continue;
      snav::sim::DoorEvent e;
      e.door = static_cast<long>(id->second);
      e.closed = key.rfind("close_", 0) == 0;
      if (key == "close_at" || key == "open_at") {
        e.time = value;
      } else if (key == "close_within" || key == "open_within") {
        if (!(value > 0)) throw std::invalid_argument(key + " must be > 0 m");
        e.within = value;
      } else {
        throw std::invalid_argument("unknown door event key '" + key +
                                    "': use close_at, close_within, open_at or open_within");
      }
      out.push_back(e);
    }
  }
  return out;
}

// What `snav run --json` prints: the case's result, judged by its status alone.
py::dict run(const std::string& scene, const std::string& start, const std::string& goal,
             const std::string& robot, const std::string& mode, long iterations, std::uint32_t seed,
             double radius, std::optional<double> time, const std::string& planner, double margin,
             double max_time, const std::vector<long>& block,
             const std::vector<std::map<std::string, double>>& doors, bool replan,
             const std::string& doorways, const std::string& path) {
  snav::harness::CaseSpec spec;
  spec.scene = scene_source(scene, doorways, std::nullopt);
  spec.robot = robot.empty() ? std::string(snav::kSourceDir) + "/models/diffbot.urdf" : robot;
  spec.from = start;
  spec.to = goal;
  spec.planner = planner_settings(mode, iterations, seed, radius, time, planner, "sequential");
  spec.margin = margin;
  spec.run.max_time = max_time;
  spec.run.door_events = door_events(doors);
  spec.run.validate();
  spec.block.assign(block.begin(), block.end());
  spec.replan = replan;
  // Another planner's path, driven and judged as `snav run --path` does.
  if (!path.empty()) {
    spec.path = snav::planner::load_path_file(path).points;
    spec.path_source = path;
  }
  if (spec.path.empty() && (start.empty() || goal.empty()))
    throw std::invalid_argument("run: give start and goal, or path");
  json j;
  {
    py::gil_scoped_release release;
    snav::harness::CaseRunner runner;
    j = snav::harness::run_case_job(runner, spec).result.to_json();
  }
  return to_python(j);
}

py::dict bench(const std::string& scene, int queries, long iterations, std::uint32_t seed,
               const std::vector<std::string>& modes, std::optional<double> time,
               std::uint32_t planner_seed, double radius, const std::string& planner,
               const std::string& out, const std::string& doorways) {
  snav::harness::BenchJob job;
  job.bench.queries = queries;
  job.bench.seed = seed;
  job.bench.planner =
      planner_settings("sps", iterations, planner_seed, radius, time, planner, "sequential");
  job.bench.modes.clear();
  for (const std::string& m : modes) job.bench.modes.push_back(snav::planner::parse_mode(m));
  job.out = out;
  json j;
  {
    py::gil_scoped_release release;
    const snav::harness::SceneSource source = scene_source(scene, doorways, std::nullopt);
    j = snav::harness::run_bench_job(source, snav::harness::load_map(source), job).summary;
  }
  return to_python(j);
}

// `snav regress SUITE --out OUT`, run locally: what `snav regress --json` prints.
py::dict regress(const std::string& suite_path, const std::string& out, int jobs, bool resume,
                 const std::string& render, const std::string& baseline_path) {
  snav::harness::RegressJob job;
  job.suite = suite_path;
  job.out = out;
  job.jobs = jobs;
  job.resume = resume;
  job.render = render;
  job.baseline = baseline_path;
  json j;
  {
    py::gil_scoped_release release;
    j = snav::harness::run_regress_job(job).document;
  }
  return to_python(j);
}

}  // namespace

PYBIND11_MODULE(snav, m) {
  m.doc() = "S-Nav semantic-geometric planning and its physics-in-the-loop harness";
  m.attr("__version__") = snav::kVersion;
  // Bad input is a ValueError with the message the CLI prints (which names the fix).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const snav::sgraph::SceneError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  using namespace py::literals;
  m.def("load_scene", &load_scene,
        "Load a scene and rebuild its map: the `snav map --json` summary", "path"_a,
        "doorways"_a = "", "sdf_resolution"_a = py::none());
  m.def("plan", &plan, "Plan one query: the `snav plan --json` document", "scene"_a, "start"_a,
        "goal"_a, "mode"_a = "sps", "iterations"_a = 0, "seed"_a = 1, "radius"_a = 0.2,
        "time"_a = py::none(), "planner"_a = "informedrrtstar", "schedule"_a = "sequential",
        "block"_a = std::vector<long>{}, "avoid"_a = std::vector<long>{}, "optimum"_a = true,
        "doorways"_a = "");
  m.def("run", &run, "Plan and drive one case in MuJoCo: the `snav run --json` document", "scene"_a,
        "start"_a = "", "goal"_a = "", "robot"_a = "", "mode"_a = "sps", "iterations"_a = 0, "seed"_a = 1,
        "radius"_a = 0.2, "time"_a = py::none(), "planner"_a = "informedrrtstar",
        "margin"_a = snav::sim::kDefaultMargin, "max_time"_a = snav::sim::RunSettings{}.max_time,
        "block"_a = std::vector<long>{}, "doors"_a = std::vector<std::map<std::string, double>>{},
        "replan"_a = true, "doorways"_a = "", "path"_a = "");
  m.def("bench", &bench, "Every mode on the same random queries: the `snav bench --json` summary",
        "scene"_a, "queries"_a = 10, "iterations"_a = 0, "seed"_a = 1,
        "modes"_a = std::vector<std::string>{"irrt", "sgraphs", "sps"}, "time"_a = py::none(),
        "planner_seed"_a = 1, "radius"_a = 0.2, "planner"_a = "informedrrtstar", "out"_a = "",
        "doorways"_a = "");
  m.def("regress", &regress, "Run a regression suite into a folder, as `snav regress` does",
        "suite"_a, "out"_a, "jobs"_a = 0, "resume"_a = false, "render"_a = "failures",
        "baseline"_a = "");
}
