#include "snav/eval/stress_summary.h"

#include "eval/statistics.h"

namespace snav::eval {
namespace {

bool crashed(const std::string& status) { return status == "Error" || status == "SimUnstable"; }

nlohmann::json stats(const std::vector<double>& v) {
  if (v.empty()) return {{"n", 0}};
  return {{"n", v.size()},
          {"median", quantile(v, 0.5)},
          {"p95", quantile(v, 0.95)},
          {"max", quantile(v, 1.0)}};
}

}  // namespace

CaseVerdict stress_verdict(const nlohmann::json& r) {
  CaseVerdict v;
  auto fail = [&](const std::string& m) {
    v.pass = false;
    v.message = m;
    return v;
  };
  const std::string status = r.value("status", "");
  if (crashed(status)) return fail("crashed: " + status + " (" + r.value("message", "") + ")");
  if (r.value("contacts", 0) > 0)
    return fail(std::to_string(r.value("contacts", 0)) + " contact(s)");
  const nlohmann::json* fd = metric_at(r, "perception.false_detections");
  if (fd && fd->is_number() && fd->get<int>() > 0)
    return fail(std::to_string(fd->get<int>()) + " false detection(s)");
  const bool route = r.value("route_existed", true);
  if (route && status != "Success")
    return fail("status " + status + " though a route existed (" + r.value("message", "") + ")");
  if (!route && status != "NoRoute") return fail("status " + status + " though no route existed");
  return v;
}

nlohmann::json stress_summary(const std::vector<nlohmann::json>& results) {
  std::size_t with_route = 0, reached = 0, without = 0, declared = 0, wrongly = 0, crashes = 0,
              contacts = 0, contact_runs = 0, false_det = 0, replans = 0, solved = 0, reused = 0,
              passed = 0;
  std::vector<double> latency, replan_s, scratch_s, ratio_to_scratch, length_ratio, detour;
  for (const nlohmann::json& r : results) {
    const std::string status = r.value("status", "");
    passed += r.value("pass", false);
    crashes += crashed(status);
    const int c = r.value("contacts", 0);
    contacts += c;
    contact_runs += c > 0;
    if (r.value("route_existed", true)) {
      ++with_route;
      reached += status == "Success";
      wrongly += status == "NoRoute";
    } else {
      ++without;
      declared += status == "NoRoute";
    }
    if (const nlohmann::json* p = metric_at(r, "perception"); p && p->is_object()) {
      false_det += p->value("false_detections", 0);
      for (const nlohmann::json& d : p->value("detections", nlohmann::json::array()))
        if (d.contains("latency_s") && d["latency_s"].is_number())
          latency.push_back(d["latency_s"].get<double>());
      for (const nlohmann::json& rp : p->value("replans", nlohmann::json::array())) {
        ++replans;
        solved += rp.value("solved", 0);
        reused += rp.value("reused", 0);
        // Quality at the replan's effort against a from-scratch plan's, path for path.
        if (rp.value("status", "") == "Success" && rp.contains("scratch_length_m") &&
            rp["scratch_length_m"].get<double>() > 0)
          length_ratio.push_back(rp.value("length_m", 0.0) / rp["scratch_length_m"].get<double>());
      }
    }
    const nlohmann::json* w = metric_at(r, "wall.replan_s");
    const nlohmann::json* sc = metric_at(r, "wall.replan_from_scratch_s");
    const nlohmann::json* rps = metric_at(r, "perception.replans");
    if (w && w->is_array())
      for (std::size_t k = 0; k < w->size(); ++k) {
        replan_s.push_back((*w)[k].get<double>());
        // Against a fresh plan only where a path came out: a NoRoute answer is a graph
        // search of microseconds either way, and its ratio says nothing.
        const bool solved =
            rps && rps->is_array() && k < rps->size() && (*rps)[k].value("status", "") == "Success";
        if (solved && sc && sc->is_array() && k < sc->size() && (*sc)[k].get<double>() > 0) {
          scratch_s.push_back((*sc)[k].get<double>());
          ratio_to_scratch.push_back((*w)[k].get<double>() / (*sc)[k].get<double>());
        }
      }
    if (const nlohmann::json* d = metric_at(r, "detour.ratio"); d && d->is_number())
      detour.push_back(d->get<double>());
  }
  return {{"runs", results.size()},
          {"passed", passed},
          {"route_existed", with_route},
          {"success_when_route_existed", with_route ? double(reached) / with_route : 1.0},
          {"no_route_runs", without},
          {"no_route_declared", declared},
          {"no_route_declared_wrongly", wrongly},
          {"crashes", crashes},
          {"contacts", contacts},
          {"runs_with_contacts", contact_runs},
          {"false_detections", false_det},
          {"replans", replans},
          {"subproblems_solved", solved},
          {"subproblems_reused", reused},
          {"detection_latency_s", stats(latency)},
          {"replan_s", stats(replan_s)},
          {"replan_from_scratch_s", stats(scratch_s)},
          {"replan_over_scratch", stats(ratio_to_scratch)},
          {"replan_length_over_scratch", stats(length_ratio)},
          {"detour_ratio", stats(detour)}};
}

}  // namespace snav::eval
