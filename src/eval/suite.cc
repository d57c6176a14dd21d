#include "snav/eval/suite.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include "snav/eval/case_result.h"
#include "snav/eval/planner_benchmark.h"
#include "snav/map/global_map.h"
#include "snav/planner/planner_settings.h"
#include "snav/semantic/endpoint.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sgraph/yaml_document.h"

namespace snav::eval {

std::map<std::string, Tolerance> default_tolerances() {
  // Runs are deterministic from their seed, so on one machine every metric repeats
  // exactly; these allow for another compiler or libm, not for behaviour changes.
  return {{"planned_length_m", {0.0, 0.02}},
          {"driven_length_m", {0.0, 0.02}},
          {"time_to_goal_s", {0.5, 0.05}},
          {"cross_track_error_m.max", {0.03, 0.0}},
          {"cross_track_error_m.rms", {0.01, 0.0}},
          {"min_clearance_m", {0.02, 0.0}},
          {"contacts", {0.0, 0.0}},
          {"ratio_to_optimum", {0.01, 0.0}}};
}

namespace {

/// "Success, Collision, ... or PathSkipped": every run status a case may expect.
std::string status_names() {
  std::string out;
  const std::size_t n = std::size(sim::kRunStatuses);
  for (std::size_t k = 0; k < n; ++k)
    out += std::string(k == 0       ? ""
                       : k + 1 == n ? " or "
                                    : ", ") +
           sim::to_string(sim::kRunStatuses[k]);
  return out;
}

/// A number as a person would write it (2, 0.5, 1e+30).
std::string shortest(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
using sgraph::SceneError;

std::string resolve(const std::string& base, const std::string& p) {
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(base) / p).lexically_normal().string();
}

// Every key a suite may hold, so that a misspelt one (`bonds:`, `expct:`) is refused instead
// of silently leaving a check out.
const std::vector<std::string> kSuiteKeys = {"name", "defaults", "cases"};
const std::vector<std::string> kCaseKeys = {
    "id",         "scene",   "robot",      "from",         "to",     "mode",
    "modes",      "planner", "iterations", "time",         "seed",   "max_time",
    "expect",     "block",   "doors",      "random_doors", "replan", "bounds",
    "tolerances", "random",  "path",       "trajectory"};
const std::vector<std::string> kDoorEventKeys = {"id", "close_at", "open_at", "close_within",
                                                 "open_within"};
const std::vector<std::string> kRandomKeys = {"count", "seed", "clearance"};
const std::vector<std::string> kRandomDoorsKeys = {"count", "rate", "seed", "reopen_after"};
const std::vector<std::string> kBoundKeys = {"min", "max"};
const std::vector<std::string> kToleranceKeys = {"abs", "rel"};

/// Case ids name files and folders (the report's media/<id>/) and reach shells in CI
/// scripts: only characters that are safe in all of them.
std::string id_problem(const std::string& id) {
  if (id.size() > 100) return "is " + std::to_string(id.size()) + " characters long, more than 100";
  if (id.front() == '.' || id.front() == '-')
    return std::string("starts with `") + id.front() + "`";
  for (const char c : id) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') return "holds white space";
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    if (!safe) return std::string("holds `") + c + "`, unsafe in a file name";
  }
  return {};
}

/// The planner mode `name`, written at `node`; refused with the file, the line and the case.
planner::Mode mode_of(const sgraph::YamlDocument& doc, const YAML::Node& node,
                      const std::string& name, const std::string& tag) {
  try {
    return planner::parse_mode(name);
  } catch (const std::invalid_argument&) {
    throw SceneError(doc.where(node), tag, "unknown mode '" + name + "'",
                     "use irrt, sgraphs or sps");
  }
}

class CaseReader {
 public:
  CaseReader(const sgraph::YamlDocument& doc, const YAML::Node& defaults, std::string base)
      : doc_(doc), defaults_(defaults), base_(std::move(base)) {}

  /// One case as written (before `modes` and `random` expand it).
  SuiteCase read(const YAML::Node& c, const std::string& tag) const {
    SuiteCase k;
    k.line = doc_.line_of(c);
    k.id = sgraph::read_string_or(doc_, c, "id", tag, "");
    k.scene = resolve(base_, field(c, "scene", "", tag));
    k.robot = resolve(base_, field(c, "robot", "", tag));
    k.from = field(c, "from", "", tag);
    k.to = field(c, "to", "", tag);
    k.mode = mode_of(doc_, c, field(c, "mode", "sps", tag), tag);
    k.planner = field(c, "planner", "informedrrtstar", tag);
    const std::string expect = field(c, "expect", "Success", tag);
    k.iterations =
        static_cast<long>(integer(c, "iterations", 1500, 1, planner::kMaxIterations, tag));
    // A time budget is honest wall time (what a robot gets) but not reproducible: a case
    // with `time:` and no `iterations:` of its own plans against the clock.
    k.time_budget = number(c, "time", 0, tag);
    const bool has_time = c["time"] || defaults_["time"];
    if ((has_time && !(k.time_budget > 0)) || k.time_budget > 600)
      throw SceneError(doc_.where(c), tag, "`time` must be in (0, 600] s",
                       "give the planning budget in seconds, or drop `time` to plan by iterations");
    if (k.time_budget > 0 && !c["iterations"]) k.iterations = 0;
    k.seed = static_cast<std::uint32_t>(integer(c, "seed", 1, 0, 4294967295LL, tag));
    k.max_time = number(c, "max_time", 120, tag);
    if (k.scene.empty())
      throw SceneError(doc_.where(c), tag, "has no `scene`", "name a scene file");
    if (!(k.max_time > 0 && k.max_time <= 3600))
      throw SceneError(doc_.where(c), tag, "`max_time` must be in (0, 3600] s", "");
    try {
      k.expect_status = parse_case_status(expect);
      if (!k.expect_status) throw std::invalid_argument("Error is not a run's ending");
    } catch (const std::invalid_argument&) {
      throw SceneError(doc_.where(c), tag, "unknown expected status '" + expect + "'",
                       "use " + status_names());
    }
    for (const YAML::Node& d :
         sgraph::read_sequence(doc_, holder(c, "block"), "block", tag, false)) {
      try {
        k.block.push_back(d.as<long>());
      } catch (const YAML::Exception&) {
        throw SceneError(doc_.where(d), tag, "`block` holds a non-integer", "list doorway ids");
      }
    }
    for (const YAML::Node& d :
         sgraph::read_sequence(doc_, holder(c, "doors"), "doors", tag, false)) {
      if (!d.IsMap())
        throw SceneError(doc_.where(d), tag, "a door event must be a map",
                         "write `- {id: 104, close_at: 2.0, open_at: 8.0}`");
      const long id = sgraph::read_id(doc_, d, "id", tag + " door event");
      const std::string what = tag + " door " + std::to_string(id);
      sgraph::check_keys(doc_, d, what, kDoorEventKeys);
      bool any = false;
      for (const bool closing : {true, false}) {
        const std::string verb = closing ? "close" : "open";
        const bool at = static_cast<bool>(d[verb + "_at"]),
                   near = static_cast<bool>(d[verb + "_within"]);
        if (!at && !near) continue;
        any = true;
        sim::DoorEvent e{id, 0.0, closing, 0.0};
        if (at) e.time = sgraph::read_number(doc_, d, verb + "_at", what);
        if (near) e.within = sgraph::read_number(doc_, d, verb + "_within", what);
        if (e.time < 0 || e.within < 0 || (near && e.within == 0))
          throw SceneError(doc_.where(d), tag,
                           "door " + std::to_string(id) + ": " + verb + "_at must be >= 0 s and " +
                               verb + "_within > 0 m",
                           "");
        k.doors.push_back(e);
      }
      if (!any)
        throw SceneError(
            doc_.where(d), tag,
            "door event " + std::to_string(id) + " has neither close_at nor open_at (nor *_within)",
            "give close_at / close_within (m), open_at / open_within, or both");
    }
    const std::string replan = field(c, "replan", "true", tag);
    if (replan != "true" && replan != "false")
      throw SceneError(doc_.where(c), tag, "`replan` must be true or false", "");
    k.replan = replan == "true";
    if (const std::string p = field(c, "path", "", tag); !p.empty()) k.path = resolve(base_, p);
    const std::string trajectory = field(c, "trajectory", "false", tag);
    if (trajectory != "true" && trajectory != "false" && trajectory != "csv" && trajectory != "tum")
      throw SceneError(doc_.where(c), tag, "`trajectory` must be true, false, csv or tum",
                       "write `trajectory: true` (CSV) or `trajectory: tum` (for evo)");
    k.trajectory = trajectory == "false" ? "" : trajectory == "true" ? "csv" : trajectory;
    k.bounds = bounds(defaults_, "defaults");
    for (const auto& [metric, bound] : bounds(c, tag)) k.bounds[metric] = bound;
    k.tolerances = default_tolerances();
    read_tolerances(defaults_, "defaults", k.tolerances);
    read_tolerances(c, tag, k.tolerances);
    return k;
  }

  // Every text field is checked like a name: paths, rooms and modes are echoed in messages.
  std::string field(const YAML::Node& c, const char* key, const std::string& fallback,
                    const std::string& tag) const {
    const std::string d = sgraph::read_name_or(doc_, defaults_, key, "defaults", fallback);
    return sgraph::read_name_or(doc_, c, key, tag, d);
  }
  /// The map `key` is read from: the case when it gives one, else `defaults`.
  const YAML::Node& holder(const YAML::Node& c, const char* key) const {
    return c[key] ? c : defaults_;
  }
  long long integer(const YAML::Node& c, const char* key, long long fallback, long long min,
                    long long max, const std::string& tag) const {
    const long long d =
        sgraph::read_integer_or(doc_, defaults_, key, "defaults", fallback, min, max);
    return sgraph::read_integer_or(doc_, c, key, tag, d, min, max);
  }
  double number(const YAML::Node& c, const char* key, double fallback,
                const std::string& tag) const {
    const double d = sgraph::read_number_or(doc_, defaults_, key, "defaults", fallback);
    return sgraph::read_number_or(doc_, c, key, tag, d);
  }

 private:
  std::map<std::string, Bound> bounds(const YAML::Node& c, const std::string& tag) const {
    std::map<std::string, Bound> out;
    const YAML::Node b = c["bounds"];
    if (!b) return out;
    if (!b.IsMap())
      throw SceneError(doc_.where(b), tag, "`bounds` must be a map metric: {min, max}", "");
    for (const auto& kv : b) {
      const std::string metric = kv.first.Scalar();
      if (!kv.second.IsMap())
        throw SceneError(doc_.where(kv.second), tag, "bound '" + metric + "' must be a map",
                         "write `" + metric + ": {min: ..., max: ...}`");
      sgraph::check_keys(doc_, kv.second, tag + " bound " + metric, kBoundKeys);
      Bound bound;
      if (kv.second["min"])
        bound.min = sgraph::read_number(doc_, kv.second, "min", tag + " bound " + metric);
      if (kv.second["max"])
        bound.max = sgraph::read_number(doc_, kv.second, "max", tag + " bound " + metric);
      if (!bound.min && !bound.max)
        throw SceneError(doc_.where(kv.second), tag,
                         "bound '" + metric + "' has neither min nor max", "give min, max or both");
      if (bound.min && bound.max && *bound.min > *bound.max)
        throw SceneError(doc_.where(kv.second), tag,
                         "bound '" + metric + "' has min " + shortest(*bound.min) + " above max " +
                             shortest(*bound.max),
                         "no value can pass: swap them or widen the range");
      out[metric] = bound;
    }
    return out;
  }
  void read_tolerances(const YAML::Node& c, const std::string& tag,
                       std::map<std::string, Tolerance>& out) const {
    const YAML::Node t = c["tolerances"];
    if (!t) return;
    if (!t.IsMap())
      throw SceneError(doc_.where(t), tag, "`tolerances` must be a map metric: {abs, rel}", "");
    for (const auto& kv : t) {
      const std::string metric = kv.first.Scalar();
      const std::string what = tag + " tolerance " + metric;
      if (kv.second.IsScalar() && kv.second.Scalar() == "ignore") {
        out.erase(metric);  // recorded in the baseline, never compared
        continue;
      }
      if (!kv.second.IsMap())
        throw SceneError(
            doc_.where(kv.second), tag, "tolerance '" + metric + "' must be a map or `ignore`",
            "write `" + metric + ": {abs: ..., rel: ...}` or `" + metric + ": ignore`");
      sgraph::check_keys(doc_, kv.second, what, kToleranceKeys);
      Tolerance tol;
      tol.abs = sgraph::read_number_or(doc_, kv.second, "abs", what, 0);
      tol.rel = sgraph::read_number_or(doc_, kv.second, "rel", what, 0);
      if (tol.abs < 0 || tol.rel < 0)
        throw SceneError(doc_.where(kv.second), tag, "tolerance '" + metric + "' is negative",
                         "give abs and rel >= 0, or `ignore`");
      out[metric] = tol;
    }
  }

  const sgraph::YamlDocument& doc_;
  YAML::Node defaults_;
  std::string base_;
};

using MapOf = std::function<std::shared_ptr<const map::GlobalMap>(const std::string&)>;

[[noreturn]] void too_many_cases(const sgraph::YamlDocument& doc, const YAML::Node& c,
                                 const std::string& tag, std::size_t max_cases) {
  throw SceneError(doc.where(c), tag,
                   "the suite expands to more than " + std::to_string(max_cases) + " cases",
                   "split it into several suites, or use `snav stress` for many runs");
}

/// `random: {count, seed, clearance}` pairs on the case's scene; refused before any is
/// drawn when more than `max_pairs`.
std::vector<SuiteCase> expand_random(const sgraph::YamlDocument& doc, const YAML::Node& r,
                                     const SuiteCase& k, const std::string& tag,
                                     const MapOf& map_of, std::size_t max_pairs,
                                     std::size_t max_cases) {
  if (!r.IsMap())
    throw SceneError(doc.where(r), tag, "`random` must be a map",
                     "write `random: {count: 10, seed: 7, clearance: 0.4}`");
  sgraph::check_keys(doc, r, tag + " random", kRandomKeys);
  if (!r["count"])
    throw SceneError(doc.where(r), tag, "`random` has no `count`", "give the number of pairs");
  const long long count = sgraph::read_integer_or(doc, r, "count", tag + " random", 0, 1, 100000);
  const long long seed =
      sgraph::read_integer_or(doc, r, "seed", tag + " random", 1, 0, 4294967295LL);
  const double clearance = sgraph::read_number_or(doc, r, "clearance", tag + " random", 0.4);
  if (!(clearance >= 0 && clearance < 5))
    throw SceneError(doc.where(r), tag, "random `clearance` must be in [0, 5) m", "");
  if (!k.from.empty() || !k.to.empty())
    throw SceneError(doc.where(r), tag, "has both `random` and `from`/`to`", "give one of them");
  if (!k.path.empty())
    throw SceneError(doc.where(r), tag,
                     "has both `random` and `path`: the same path would be driven once per pair",
                     "a path is driven as it is, with its own ends: drop `random`");
  if (static_cast<std::size_t>(count) > max_pairs) too_many_cases(doc, r, tag, max_cases);
  const std::shared_ptr<const map::GlobalMap> held = map_of(k.scene);
  const map::GlobalMap& m = *held;
  std::vector<RandomPair> pairs;
  try {
    pairs = random_pairs(m, static_cast<int>(count), static_cast<std::uint32_t>(seed), clearance);
  } catch (const std::invalid_argument& e) {
    throw SceneError(doc.where(r), tag, e.what(), "lower `clearance`");
  }
  std::vector<SuiteCase> out;
  const int width = count > 1000 ? 5 : 3;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    SuiteCase c = k;
    char idx[32];
    std::snprintf(idx, sizeof idx, "%0*zu", width, i);
    c.id = k.id + "-" + idx;
    c.from = semantic::format_point(pairs[i].start);
    c.to = semantic::format_point(pairs[i].goal);
    c.seed = k.seed + static_cast<std::uint32_t>(i);  // each pair its own planner seed
    out.push_back(c);
  }
  return out;
}

/// `random_doors: {count, rate, seed, reopen_after}`: `count` distinct doorways of the scene,
/// closing at the times of a Poisson process of `rate` per simulated second.
void add_random_doors(const sgraph::YamlDocument& doc, const YAML::Node& r, SuiteCase& k,
                      const std::string& tag, const MapOf& map_of) {
  if (!r.IsMap() || !r["count"] || !r["rate"])
    throw SceneError(doc.where(r), tag, "`random_doors` needs `count` and `rate`",
                     "write `random_doors: {count: 2, rate: 0.05, seed: 3}`");
  sgraph::check_keys(doc, r, tag + " random_doors", kRandomDoorsKeys);
  const long long count =
      sgraph::read_integer_or(doc, r, "count", tag + " random_doors", 0, 1, 1000);
  const long long seed =
      sgraph::read_integer_or(doc, r, "seed", tag + " random_doors", 1, 0, 4294967295LL);
  const double rate = sgraph::read_number(doc, r, "rate", tag + " random_doors");
  const double reopen = sgraph::read_number_or(doc, r, "reopen_after", tag + " random_doors", 0);
  if (!(rate > 0 && rate <= 100) || reopen < 0)
    throw SceneError(doc.where(r), tag,
                     "random_doors: `rate` must be in (0, 100] per s and "
                     "`reopen_after` >= 0 s",
                     "");
  const std::shared_ptr<const map::GlobalMap> held = map_of(k.scene);
  const map::GlobalMap& m = *held;
  std::vector<long> ids;
  for (const map::DoorwayPassage& d : m.doorways()) ids.push_back(d.id);
  std::mt19937 rng(static_cast<std::uint32_t>(seed));
  std::shuffle(ids.begin(), ids.end(), rng);
  std::exponential_distribution<double> gap(rate);
  double t = 0;
  for (long long j = 0; j < std::min<long long>(count, static_cast<long long>(ids.size())); ++j) {
    t += gap(rng);
    k.doors.push_back({ids[j], t, true, 0.0});
    if (reopen > 0) k.doors.push_back({ids[j], t + reopen, false, 0.0});
  }
}

Suite parse_suite_document(const sgraph::YamlDocument& doc, const std::string& path,
                           const SuiteOptions& options) {
  Suite s;
  s.file = path;
  // Each scene's map built once however many random cases it has (a suite of twelve
  // random cases on three scenes built twelve maps).
  std::map<std::string, std::shared_ptr<const map::GlobalMap>> built;
  const MapOf map_of = options.map_of ? options.map_of : [&built](const std::string& scene) {
    std::shared_ptr<const map::GlobalMap>& m = built[scene];
    if (!m)
      m = std::make_shared<const map::GlobalMap>(
          map::GlobalMap::build(sgraph::load_scene(scene).scene));
    return m;
  };
  const std::size_t max_cases = options.max_cases;
  sgraph::check_keys(doc, doc.root, "suite", kSuiteKeys);
  s.name = sgraph::read_name_or(doc, doc.root, "name", "suite",
                                std::filesystem::path(path).stem().string());
  const YAML::Node defaults =
      doc.root["defaults"] ? doc.root["defaults"] : YAML::Node(YAML::NodeType::Map);
  if (!defaults.IsMap())
    throw SceneError(doc.where(defaults), "defaults", "must be a map", "write `defaults: {...}`");
  if (defaults["id"])
    throw SceneError(doc.where(defaults["id"]), "defaults", "`id` cannot be a default",
                     "give every case its own id");
  sgraph::check_keys(doc, defaults, "defaults", kCaseKeys);
  const CaseReader reader(doc, defaults, std::filesystem::path(path).parent_path().string());
  std::set<std::string> ids;
  int index = 0;
  for (const YAML::Node& c : sgraph::read_sequence(doc, doc.root, "cases", "suite", true)) {
    ++index;
    if (!c.IsMap())
      throw SceneError(doc.where(c), "", "a case must be a map", "write `- id: ..., scene: ...`");
    const std::string number = "case #" + std::to_string(index);
    const std::string id = sgraph::read_name_or(doc, c, "id", number, "");
    if (id.empty())
      throw SceneError(doc.where(c), number, "has no `id`", "give every case a unique id");
    if (const std::string why = id_problem(id); !why.empty())
      throw SceneError(doc.where(c["id"]), number, "the id '" + id + "' " + why,
                       "case ids name files and folders: use letters, digits, '.', '_' and '-', "
                       "not '.' or '-' first, at most 100 characters");
    const std::string tag = "case '" + id + "'";
    sgraph::check_keys(doc, c, tag, kCaseKeys);
    SuiteCase k;
    try {
      k = reader.read(c, tag);
    } catch (const YAML::Exception& e) {
      // A shape the reader did not foresee (found by fuzzing): refused with its line.
      throw SceneError(doc.where(c), tag, "unexpected structure: " + e.msg,
                       "compare the case with the suite format (docs/regression.md)");
    }
    // `random`, `random_doors` and `modes` may sit in `defaults`; a case's own `from`/`to`
    // or `path` keeps it from taking the defaults' `random`, its own `mode` from taking
    // their `modes`.
    const bool fixed_ends = c["from"] || c["to"] || c["path"];
    const YAML::Node& modes_from = (c["modes"] || c["mode"]) ? c : defaults;
    const YAML::Node modes = modes_from["modes"];
    if (modes && !k.path.empty())
      throw SceneError(doc.where(modes), tag,
                       "has both `path` and `modes`: the same path would be driven once per mode",
                       "a path is driven as it is: drop `modes`, or give the case its own "
                       "`mode:` where `modes` sits in `defaults`");
    const std::size_t per_pair =
        modes ? std::max<std::size_t>(
                    1, sgraph::read_sequence(doc, modes_from, "modes", tag, false).size())
              : 1;
    if (const YAML::Node rd = c["random_doors"] ? c["random_doors"] : defaults["random_doors"])
      add_random_doors(doc, rd, k, tag, map_of);
    std::vector<SuiteCase> expanded;
    if (const YAML::Node r = (c["random"] || fixed_ends) ? c["random"] : defaults["random"]) {
      const std::size_t room = max_cases > s.cases.size() ? max_cases - s.cases.size() : 0;
      expanded = expand_random(doc, r, k, tag, map_of, room / per_pair, max_cases);
    } else {
      // A given path brings its own ends.
      if (k.path.empty() && (k.from.empty() || k.to.empty()))
        throw SceneError(doc.where(c), tag, "needs `from` and `to`, or `random`, or `path`",
                         "give both");
      expanded = {k};
    }
    if (modes) {
      std::vector<SuiteCase> per_mode;
      for (const YAML::Node& m : sgraph::read_sequence(doc, modes_from, "modes", tag, false)) {
        if (!m.IsScalar())
          throw SceneError(doc.where(m), tag, "`modes` holds a non-name",
                           "list irrt, sgraphs, sps");
        for (SuiteCase e : expanded) {
          e.mode = mode_of(doc, m, m.Scalar(), tag);
          e.id += "/" + m.Scalar();
          per_mode.push_back(e);
        }
      }
      if (per_mode.empty()) throw SceneError(doc.where(modes), tag, "`modes` is empty", "");
      expanded = per_mode;
    }
    // Expanding is cheap a case but not without end: two million random cases once took
    // 43 s and 3 GB before the first ran (random pairs are refused before they are drawn).
    if (s.cases.size() + expanded.size() > max_cases) too_many_cases(doc, c, tag, max_cases);
    for (const SuiteCase& e : expanded) {
      if (!ids.insert(e.id).second)
        throw SceneError(doc.where(c), tag, "duplicate case id '" + e.id + "'",
                         "give every case a unique id");
      s.cases.push_back(e);
    }
  }
  if (s.cases.empty())
    throw SceneError({path, 0}, "", "the suite has no cases", "list cases under `cases:`");
  return s;
}

}  // namespace

Suite load_suite(const std::string& path, const SuiteOptions& options) {
  return parse_suite_document(sgraph::read_last_document(path), path, options);
}

Suite parse_suite(const std::string& text, const std::string& path, const SuiteOptions& options) {
  return parse_suite_document(sgraph::parse_last_document(text, path), path, options);
}

}  // namespace snav::eval
