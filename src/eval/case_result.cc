#include "snav/eval/case_result.h"

#include <sstream>
#include <stdexcept>

#include "snav/eval/result_store.h"

namespace snav::eval {
namespace {

using json = nlohmann::json;

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(); }

/// Removes `key` from `j` and returns it (null when absent).
json take(json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) return json();
  json v = std::move(*it);
  j.erase(it);
  return v;
}

std::optional<double> number_or_null(const json& v) {
  return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
}

}  // namespace

double WallTimes::total() const { return planning_s.value_or(0) + simulation_s.value_or(0); }

std::optional<sim::RunStatus> parse_case_status(const std::string& name) {
  if (name == "Error") return std::nullopt;
  for (sim::RunStatus s : sim::kRunStatuses)
    if (name == sim::to_string(s)) return s;
  throw std::invalid_argument("`status` '" + name + "' is no run status");
}

std::string CaseResult::status_name() const { return status ? sim::to_string(*status) : "Error"; }

json CaseResult::to_json() const {
  json j = figures.is_object() ? figures : json::object();
  j["schema_version"] = schema_version;
  j["case"] = case_id;
  if (!fingerprint.empty()) j["fingerprint"] = fingerprint;
  j["status"] = status_name();
  j["message"] = message;
  j["mode"] = mode;
  j["contacts"] = contacts;
  if (route_existed) j["route_existed"] = *route_existed;
  if (perception) {
    const Perception& p = *perception;
    json dets = json::array(), reps = json::array(), log = json::array();
    for (const DetectionRecord& d : p.detections)
      dets.push_back({{"time_s", d.time_s},
                      {"doorway", d.doorway},
                      {"distance_m", d.distance_m},
                      {"rays", d.rays},
                      {"hits", d.hits},
                      {"false_detection", d.false_detection},
                      {"latency_s", optional_number(d.latency_s)}});
    for (const ReplanRecord& r : p.replans) {
      reps.push_back({{"time_s", r.time_s},
                      {"doorway", r.doorway},
                      {"solved", r.solved},
                      {"reused", r.reused},
                      {"status", r.status},
                      {"length_m", r.length_m}});
      if (r.scratch_length_m) reps.back()["scratch_length_m"] = *r.scratch_length_m;
    }
    for (const DoorLogRecord& e : p.door_log)
      log.push_back({{"time_s", e.time_s}, {"doorway", e.doorway}, {"closed", e.closed}});
    j["perception"] = {{"replan", p.replan},
                       {"scans", p.scans},
                       {"detection_count", p.detections.size()},
                       {"replan_count", p.replans.size()},
                       {"detections", dets},
                       {"false_detections", p.false_detections},
                       {"replans", reps},
                       {"door_log", log}};
  }
  if (detour)
    j["detour"] = {{"driven_m", detour->driven_m},
                   {"optimum_with_closures_m", detour->optimum_with_closures_m},
                   {"ratio", detour->ratio}};
  if (wall) {
    json w = json::object();
    if (wall->planning_s) w["planning_s"] = *wall->planning_s;
    if (wall->simulation_s) w["simulation_s"] = *wall->simulation_s;
    if (wall->real_time_factor) w["real_time_factor"] = *wall->real_time_factor;
    w["replan_s"] = wall->replan_s;
    if (wall->replan_from_scratch_s) w["replan_from_scratch_s"] = *wall->replan_from_scratch_s;
    j["wall"] = w;
  }
  if (metrics) j["metrics"] = metrics->to_json();
  j["pass"] = pass;
  j["failure"] = failure;
  if (baseline) {
    json deltas = json::array();
    for (const MetricDelta& d : *baseline)
      deltas.push_back(
          {{"metric", d.metric}, {"value", d.value}, {"baseline", d.baseline}, {"ok", d.ok}});
    j["baseline"] = deltas;
  }
  if (!media.empty()) j["media"] = media;
  if (media_error) j["media_error"] = *media_error;
  if (!provenance.empty()) j["provenance"] = provenance;
  return j;
}

CaseResult CaseResult::from_json(const json& doc) {
  if (std::string why = result_shape_problem(doc); !why.empty()) throw std::invalid_argument(why);
  try {
    return parse(doc);
  } catch (const json::exception& e) {
    // A field the shape check leaves untyped holds the wrong type: still a refusal.
    throw std::invalid_argument(std::string("a field of the wrong type: ") + e.what());
  }
}

CaseResult CaseResult::parse(const json& doc) {
  json j = doc;
  CaseResult r;
  if (const json v = take(j, "schema_version"); !v.is_null()) {
    if (!v.is_number_integer() || v.get<int>() != kCaseResultSchema)
      throw std::invalid_argument("`schema_version` " + v.dump() + " is not " +
                                  std::to_string(kCaseResultSchema) +
                                  " (written by another version of snav: run it again)");
  }
  r.case_id = take(j, "case").get<std::string>();
  if (const json v = take(j, "fingerprint"); v.is_string()) r.fingerprint = v.get<std::string>();
  r.status = parse_case_status(take(j, "status").get<std::string>());
  if (const json v = take(j, "message"); v.is_string()) r.message = v.get<std::string>();
  if (const json v = take(j, "mode"); v.is_string()) r.mode = v.get<std::string>();
  if (const json v = take(j, "contacts"); v.is_number_integer()) r.contacts = v.get<int>();
  if (const json v = take(j, "route_existed"); v.is_boolean()) r.route_existed = v.get<bool>();
  if (json p = take(j, "perception"); p.is_object()) {
    Perception q;
    q.replan = p.value("replan", false);
    q.scans = p.value("scans", 0L);
    q.false_detections = p.value("false_detections", 0);
    for (const json& d : p.value("detections", json::array())) {
      DetectionRecord e;
      e.time_s = d.value("time_s", 0.0);
      e.doorway = d.value("doorway", 0L);
      e.distance_m = d.value("distance_m", 0.0);
      e.rays = d.value("rays", 0);
      e.hits = d.value("hits", 0);
      e.false_detection = d.value("false_detection", false);
      if (d.contains("latency_s")) e.latency_s = number_or_null(d["latency_s"]);
      q.detections.push_back(e);
    }
    for (const json& d : p.value("replans", json::array())) {
      ReplanRecord e;
      e.time_s = d.value("time_s", 0.0);
      e.doorway = d.value("doorway", 0L);
      e.solved = d.value("solved", 0);
      e.reused = d.value("reused", 0);
      e.status = d.value("status", "");
      e.length_m = d.value("length_m", 0.0);
      if (d.contains("scratch_length_m"))
        e.scratch_length_m = number_or_null(d["scratch_length_m"]);
      q.replans.push_back(e);
    }
    for (const json& d : p.value("door_log", json::array()))
      if (d.is_object())
        q.door_log.push_back(
            {d.value("time_s", 0.0), d.value("doorway", 0L), d.value("closed", false)});
    r.perception = q;
  }
  if (json d = take(j, "detour"); d.is_object())
    r.detour = Detour{d.value("driven_m", 0.0), d.value("optimum_with_closures_m", 0.0),
                      d.value("ratio", 0.0)};
  if (json w = take(j, "wall"); w.is_object()) {
    WallTimes t;
    if (w.contains("planning_s")) t.planning_s = number_or_null(w["planning_s"]);
    if (w.contains("simulation_s")) t.simulation_s = number_or_null(w["simulation_s"]);
    if (w.contains("real_time_factor")) t.real_time_factor = number_or_null(w["real_time_factor"]);
    if (w.contains("replan_s") && w["replan_s"].is_array())
      t.replan_s = w["replan_s"].get<std::vector<double>>();
    if (w.contains("replan_from_scratch_s") && w["replan_from_scratch_s"].is_array())
      t.replan_from_scratch_s = w["replan_from_scratch_s"].get<std::vector<double>>();
    r.wall = t;
  }
  if (json m = take(j, "metrics"); !m.is_null()) r.metrics = RunMetrics::from_json(m);
  r.pass = take(j, "pass").get<bool>();
  if (const json v = take(j, "failure"); v.is_string()) r.failure = v.get<std::string>();
  if (json b = take(j, "baseline"); b.is_array()) {
    std::vector<MetricDelta> deltas;
    for (const json& d : b)
      deltas.push_back({d.value("metric", ""), d.value("value", ""), d.value("baseline", ""),
                        d.value("ok", true), ""});
    r.baseline = deltas;
  }
  if (json m = take(j, "media"); m.is_object())
    for (const auto& [k, v] : m.items()) r.media[k] = v.get<std::string>();
  if (const json v = take(j, "media_error"); v.is_string()) r.media_error = v.get<std::string>();
  if (json p = take(j, "provenance"); p.is_object()) r.provenance = std::move(p);
  r.figures = std::move(j);
  return r;
}

std::optional<json> metric_at(const CaseResult& result, const std::string& dotted) {
  const json doc = result.to_json();
  const json* node = &doc;
  std::stringstream ss(dotted);
  std::string part;
  while (node && std::getline(ss, part, '.'))
    node = node->is_object() && node->contains(part) ? &(*node)[part] : nullptr;
  if (!node) return std::nullopt;
  return *node;
}

}  // namespace snav::eval
