#include "eval/suite.h"

#include <filesystem>
#include <set>

#include "sgraph/scene_error.h"
#include "sgraph/yaml_document.h"

namespace snav::eval {

namespace {
using sgraph::SceneError;

std::string resolve(const std::string& base, const std::string& p) {
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(base) / p).lexically_normal().string();
}
}  // namespace

Suite load_suite(const std::string& path) {
  const sgraph::YamlDocument doc = sgraph::read_last_document(path);
  Suite s;
  s.file = path;
  s.name = sgraph::read_string_or(doc, doc.root, "name", "suite",
                                  std::filesystem::path(path).stem().string());
  const std::string base = std::filesystem::path(path).parent_path().string();
  const YAML::Node defaults =
      doc.root["defaults"] ? doc.root["defaults"] : YAML::Node(YAML::NodeType::Map);
  std::set<std::string> ids;
  for (const YAML::Node& c : sgraph::read_sequence(doc, doc.root, "cases", "suite", true)) {
    SuiteCase k;
    k.line = doc.line_of(c);
    if (!c.IsMap())
      throw SceneError(doc.where(c), "", "a case must be a map", "write `- id: ..., scene: ...`");
    k.id = sgraph::read_string_or(doc, c, "id", "case", "");
    const std::string tag =
        "case " + (k.id.empty() ? "#" + std::to_string(s.cases.size() + 1) : "'" + k.id + "'");
    if (k.id.empty())
      throw SceneError(doc.where(c), tag, "has no `id`", "give every case a unique id");
    if (!ids.insert(k.id).second)
      throw SceneError(doc.where(c), tag, "duplicate case id", "give every case a unique id");
    auto field = [&](const char* key, const std::string& fallback) {
      const std::string d = sgraph::read_string_or(doc, defaults, key, "defaults", fallback);
      return sgraph::read_string_or(doc, c, key, tag, d);
    };
    auto number = [&](const char* key, double fallback) {
      const double d = sgraph::read_number_or(doc, defaults, key, "defaults", fallback);
      return sgraph::read_number_or(doc, c, key, tag, d);
    };
    k.scene = resolve(base, field("scene", ""));
    k.robot = resolve(base, field("robot", ""));
    k.from = field("from", "");
    k.to = field("to", "");
    k.mode = field("mode", "sps");
    k.planner = field("planner", "informedrrtstar");
    k.expect_status = field("expect", "Success");
    k.iterations = static_cast<long>(number("iterations", 1500));
    k.seed = static_cast<std::uint32_t>(number("seed", 1));
    k.max_time = number("max_time", 120);
    if (k.scene.empty()) throw SceneError(doc.where(c), tag, "has no `scene`", "name a scene file");
    if (k.from.empty() || k.to.empty())
      throw SceneError(doc.where(c), tag, "needs `from` and `to`", "give both");
    if (k.iterations < 1) throw SceneError(doc.where(c), tag, "`iterations` must be >= 1", "");
    static const std::set<std::string> statuses = {"Success",    "Collision", "Timeout",    "Stuck",
                                                   "PlanFailed", "NoRoute",   "SimUnstable"};
    if (!statuses.count(k.expect_status))
      throw SceneError(
          doc.where(c), tag, "unknown expected status '" + k.expect_status + "'",
          "use Success, Collision, Timeout, Stuck, PlanFailed, NoRoute or SimUnstable");
    for (const YAML::Node& d : sgraph::read_sequence(doc, c, "block", tag, false)) {
      try {
        k.block.push_back(d.as<long>());
      } catch (const YAML::Exception&) {
        throw SceneError(doc.where(d), tag, "`block` holds a non-integer", "list doorway ids");
      }
    }
    if (const YAML::Node b = c["bounds"]) {
      if (!b.IsMap())
        throw SceneError(doc.where(b), tag, "`bounds` must be a map metric: {min, max}", "");
      for (const auto& kv : b) {
        const std::string metric = kv.first.Scalar();
        Bound bound;
        if (kv.second["min"])
          bound.min = sgraph::read_number(doc, kv.second, "min", tag + " bound " + metric);
        if (kv.second["max"])
          bound.max = sgraph::read_number(doc, kv.second, "max", tag + " bound " + metric);
        if (!bound.min && !bound.max)
          throw SceneError(doc.where(kv.second), tag,
                           "bound '" + metric + "' has neither min nor max",
                           "give min, max or both");
        k.bounds[metric] = bound;
      }
    }
    s.cases.push_back(k);
  }
  if (s.cases.empty())
    throw SceneError({path, 0}, "", "the suite has no cases", "list cases under `cases:`");
  return s;
}

}  // namespace snav::eval
