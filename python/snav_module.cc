// The Python module `snav`: the jobs of `snav map`, `plan`, `run`, `bench` and `regress` as
// functions that return the documents the CLI prints with --json, as dicts.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <climits>
#include <cstdint>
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
#include "snav/harness/jobs.h"
#include "snav/harness/map_summary.h"
#include "snav/os/input_file.h"
#include "snav/planner/path_file.h"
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

// Arguments are checked before C++ sees them: pybind11 would read True as 1, truncate 100.7
// to 100 through a double, and pass "a.yaml\0junk" on to a C file API that stops at the NUL.

/// `s` as given, refused when it holds a NUL character.
const std::string& text(const std::string& s, const char* name) {
  if (s.find('\0') != std::string::npos)
    throw py::value_error(std::string(name) +
                          " holds a NUL character: no file name or text "
                          "of snav can hold one (remove it)");
  return s;
}

std::string shown(py::handle v) { return py::repr(v).cast<std::string>(); }

/// An integer argument exactly: an int (or any integer with __index__), never a bool or a
/// float, within [lo, hi].
long long integer(py::handle v, const std::string& name, long long lo, long long hi) {
  if (PyBool_Check(v.ptr()) || !PyIndex_Check(v.ptr()))
    throw py::type_error(name + " must be an integer, not " +
                         std::string(Py_TYPE(v.ptr())->tp_name) + " " + shown(v));
  const py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
  if (!i) throw py::error_already_set();
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow == 0 && x == -1 && PyErr_Occurred()) throw py::error_already_set();
  if (overflow != 0 || x < lo || x > hi)
    throw py::value_error(name + " = " + shown(v) + " is out of range [" + std::to_string(lo) +
                          ", " + std::to_string(hi) + "]");
  return x;
}

std::uint32_t seed_of(py::handle v, const char* name) {
  return static_cast<std::uint32_t>(integer(v, name, 0, 4294967295LL));
}

/// A list (or tuple) of integers, such as doorway or room ids.
std::vector<long> integers(py::handle v, const std::string& name) {
  if (!py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v))
    throw py::type_error(name + " must be a list of integers, not " +
                         std::string(Py_TYPE(v.ptr())->tp_name));
  std::vector<long> out;
  std::size_t k = 0;
  for (const py::handle item : v)
    out.push_back(static_cast<long>(
        integer(item, name + "[" + std::to_string(k++) + "]", LONG_MIN, LONG_MAX)));
  return out;
}

/// A real number: an int or a float, never a bool.
double real(py::handle v, const std::string& name) {
  if (PyBool_Check(v.ptr()) || !(PyFloat_Check(v.ptr()) || PyIndex_Check(v.ptr())))
    throw py::type_error(name + " must be a number, not " + std::string(Py_TYPE(v.ptr())->tp_name) +
                         " " + shown(v));
  return py::cast<double>(v);
}

snav::harness::SceneSource scene_source(const std::string& scene, const std::string& doorways,
                                        std::optional<double> sdf_resolution) {
  snav::harness::SceneSource s;
  s.scene = text(scene, "scene");
  s.doorways = text(doorways, "doorways");
  if (sdf_resolution) s.map.sdf_resolution = *sdf_resolution;
  return s;
}

// What `snav`'s planner options make of --mode, --planner, --time, --iterations, --seed,
// --radius and --schedule; `time` given with `iterations` bounds the query's wall time too.
snav::planner::PlannerSettings planner_settings(const std::string& mode, py::handle iterations,
                                                py::handle seed, double radius,
                                                std::optional<double> time,
                                                const std::string& planner,
                                                const std::string& schedule,
                                                const char* seed_name = "seed") {
  snav::planner::PlannerSettings s;
  s.mode = snav::planner::parse_mode(text(mode, "mode"));
  s.schedule = snav::planner::parse_schedule(text(schedule, "schedule"));
  s.planner = text(planner, "planner");
  s.iterations = static_cast<long>(integer(iterations, "iterations", 0, LONG_MAX));
  s.seed = seed_of(seed, seed_name);
  s.robot_radius = radius;
  if (time) {
    s.time_budget = *time;
    if (s.iterations > 0) s.wall_limit = *time;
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
              const std::string& mode, py::object iterations, py::object seed, double radius,
              std::optional<double> time, const std::string& planner, const std::string& schedule,
              py::object block, py::object avoid, bool optimum, const std::string& doorways) {
  snav::harness::PlanJob job;
  job.from = text(start, "start");
  job.to = text(goal, "goal");
  job.settings = planner_settings(mode, iterations, seed, radius, time, planner, schedule);
  const std::vector<long> blocked = integers(block, "block"), avoided = integers(avoid, "avoid");
  job.block.assign(blocked.begin(), blocked.end());
  job.avoid.assign(avoided.begin(), avoided.end());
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
std::vector<snav::sim::DoorEvent> door_events(py::handle doors) {
  const char* const shape =
      "a door event is {'id': ID, KEY: VALUE} with KEY one of close_at, close_within, "
      "open_at, open_within";
  if (!py::isinstance<py::list>(doors) && !py::isinstance<py::tuple>(doors))
    throw py::type_error("doors must be a list of door events: " + std::string(shape));
  std::vector<snav::sim::DoorEvent> out;
  std::size_t k = 0;
  for (const py::handle item : doors) {
    const std::string name = "doors[" + std::to_string(k++) + "]";
    if (!py::isinstance<py::dict>(item)) throw py::type_error(name + ": " + shape);
    const py::dict d = py::reinterpret_borrow<py::dict>(item);
    if (d.size() != 2 || !d.contains("id")) throw std::invalid_argument(name + ": " + shape);
    const long id = static_cast<long>(integer(d["id"], name + "['id']", LONG_MIN, LONG_MAX));
    for (const auto& [k_obj, v_obj] : d) {
      if (!py::isinstance<py::str>(k_obj)) throw py::type_error(name + ": " + shape);
      const std::string key = text(k_obj.cast<std::string>(), "a door event key");
      if (key == "id") continue;
      const double value = real(v_obj, name + "['" + key + "']");
      snav::sim::DoorEvent e;
      e.door = id;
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
             const std::string& robot, const std::string& mode, py::object iterations,
             py::object seed, double radius, std::optional<double> time, const std::string& planner,
             double margin, double max_time, py::object block, py::object doors, bool replan,
             const std::string& doorways, const std::string& path) {
  snav::harness::CaseSpec spec;
  spec.scene = scene_source(scene, doorways, std::nullopt);
  spec.robot =
      robot.empty() ? std::string(snav::kSourceDir) + "/models/diffbot.urdf" : text(robot, "robot");
  spec.from = text(start, "start");
  spec.to = text(goal, "goal");
  spec.planner = planner_settings(mode, iterations, seed, radius, time, planner, "sequential");
  spec.margin = margin;
  spec.run.max_time = max_time;
  spec.run.door_events = door_events(doors);
  spec.run.validate();
  const std::vector<long> blocked = integers(block, "block");
  spec.block.assign(blocked.begin(), blocked.end());
  spec.replan = replan;
  // Another planner's path, driven and judged as `snav run --path` does.
  if (!path.empty()) {
    spec.path = snav::planner::load_path_file(text(path, "path")).points;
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

py::dict bench(const std::string& scene, py::object queries, py::object iterations, py::object seed,
               const std::vector<std::string>& modes, std::optional<double> time,
               py::object planner_seed, double radius, const std::string& planner,
               const std::string& out, const std::string& doorways) {
  const snav::os::InputRecord inputs;  // no output of the call may replace a file it read
  snav::harness::BenchJob job;
  job.bench.queries = static_cast<int>(integer(queries, "queries", 1, 10000000));
  job.bench.seed = seed_of(seed, "seed");
  job.bench.planner = planner_settings("sps", iterations, planner_seed, radius, time, planner,
                                       "sequential", "planner_seed");
  job.bench.modes.clear();
  for (const std::string& m : modes)
    job.bench.modes.push_back(snav::planner::parse_mode(text(m, "modes")));
  job.out = text(out, "out");
  json j;
  {
    py::gil_scoped_release release;
    const snav::harness::SceneSource source = scene_source(scene, doorways, std::nullopt);
    j = snav::harness::run_bench_job(source, snav::harness::load_map(source), job).summary;
  }
  return to_python(j);
}

// `snav regress SUITE --out OUT`, run locally: what `snav regress --json` prints.
py::dict regress(const std::string& suite_path, const std::string& out, py::object jobs,
                 bool resume, const std::string& render, const std::string& baseline_path) {
  const snav::os::InputRecord inputs;  // no output of the call may replace a file it read
  snav::harness::RegressJob job;
  job.suite = text(suite_path, "suite");
  job.out = text(out, "out");
  job.jobs = static_cast<int>(integer(jobs, "jobs", 0, INT_MAX));
  job.resume = resume;
  job.render = text(render, "render");
  job.baseline = text(baseline_path, "baseline");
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
        "block"_a = py::list(), "avoid"_a = py::list(), "optimum"_a = true, "doorways"_a = "");
  m.def("run", &run, "Plan and drive one case in MuJoCo: the `snav run --json` document", "scene"_a,
        "start"_a = "", "goal"_a = "", "robot"_a = "", "mode"_a = "sps", "iterations"_a = 0,
        "seed"_a = 1, "radius"_a = 0.2, "time"_a = py::none(), "planner"_a = "informedrrtstar",
        "margin"_a = snav::sim::kDefaultMargin, "max_time"_a = snav::sim::RunSettings{}.max_time,
        "block"_a = py::list(), "doors"_a = py::list(), "replan"_a = true, "doorways"_a = "",
        "path"_a = "");
  m.def("bench", &bench, "Every mode on the same random queries: the `snav bench --json` summary",
        "scene"_a, "queries"_a = 10, "iterations"_a = 0, "seed"_a = 1,
        "modes"_a = std::vector<std::string>{"irrt", "sgraphs", "sps"}, "time"_a = py::none(),
        "planner_seed"_a = 1, "radius"_a = 0.2, "planner"_a = "informedrrtstar", "out"_a = "",
        "doorways"_a = "");
  m.def("regress", &regress, "Run a regression suite into a folder, as `snav regress` does",
        "suite"_a, "out"_a, "jobs"_a = 0, "resume"_a = false, "render"_a = "failures",
        "baseline"_a = "");
}
