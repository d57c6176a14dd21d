#include "snav/eval/stress_summary.h"

#include "eval/statistics.h"

namespace snav::eval {
namespace {

SampleStats stats(const std::vector<double>& v) {
  if (v.empty()) return {};
  return {v.size(), quantile(v, 0.5), quantile(v, 0.95), quantile(v, 1.0)};
}

}  // namespace

nlohmann::json SampleStats::to_json() const {
  if (n == 0) return {{"n", 0}};
  return {{"n", n}, {"median", median}, {"p95", p95}, {"max", max}};
}

CaseVerdict stress_verdict(const CaseResult& r) {
  CaseVerdict v;
  auto fail = [&](const std::string& m) {
    v.pass = false;
    v.message = m;
    return v;
  };
  const std::string status = r.status_name();
  if (r.crashed()) return fail("crashed: " + status + " (" + r.message + ")");
  if (r.contacts > 0) return fail(std::to_string(r.contacts) + " contact(s)");
  if (r.perception && r.perception->false_detections > 0)
    return fail(std::to_string(r.perception->false_detections) + " false detection(s)");
  const bool route = r.route_existed.value_or(true);
  if (route && !r.succeeded())
    return fail("status " + status + " though a route existed (" + r.message + ")");
  if (!route && r.status != sim::RunStatus::NoRoute)
    return fail("status " + status + " though no route existed");
  return v;
}

StressSummary stress_summary(const std::vector<CaseResult>& results) {
  StressSummary s;
  std::size_t reached = 0;
  std::vector<double> latency, replan_s, scratch_s, ratio_to_scratch, length_ratio, detour;
  for (const CaseResult& r : results) {
    s.passed += r.pass;
    s.crashes += r.crashed();
    s.contacts += r.contacts;
    s.runs_with_contacts += r.contacts > 0;
    if (r.route_existed.value_or(true)) {
      ++s.route_existed;
      reached += r.succeeded();
      s.no_route_declared_wrongly += r.status == sim::RunStatus::NoRoute;
    } else {
      ++s.no_route_runs;
      s.no_route_declared += r.status == sim::RunStatus::NoRoute;
    }
    const std::vector<ReplanRecord>* rps = r.perception ? &r.perception->replans : nullptr;
    if (r.perception) {
      s.false_detections += r.perception->false_detections;
      for (const DetectionRecord& d : r.perception->detections)
        if (d.latency_s) latency.push_back(*d.latency_s);
      for (const ReplanRecord& rp : *rps) {
        ++s.replans;
        s.subproblems_solved += rp.solved;
        s.subproblems_reused += rp.reused;
        // Quality at the replan's effort against a from-scratch plan's, path for path.
        if (rp.status == "Success" && rp.scratch_length_m && *rp.scratch_length_m > 0)
          length_ratio.push_back(rp.length_m / *rp.scratch_length_m);
      }
    }
    if (r.wall) {
      const std::vector<double>& w = r.wall->replan_s;
      for (std::size_t k = 0; k < w.size(); ++k) {
        replan_s.push_back(w[k]);
        // Against a fresh plan only where a path came out: a NoRoute answer is a graph
        // search of microseconds either way, and its ratio says nothing.
        const bool solved = rps && k < rps->size() && (*rps)[k].status == "Success";
        const std::vector<double>* sc =
            r.wall->replan_from_scratch_s ? &*r.wall->replan_from_scratch_s : nullptr;
        if (solved && sc && k < sc->size() && (*sc)[k] > 0) {
          scratch_s.push_back((*sc)[k]);
          ratio_to_scratch.push_back(w[k] / (*sc)[k]);
        }
      }
    }
    if (r.detour) detour.push_back(r.detour->ratio);
  }
  s.runs = results.size();
  s.success_when_route_existed = s.route_existed ? double(reached) / s.route_existed : 1.0;
  s.detection_latency_s = stats(latency);
  s.replan_s = stats(replan_s);
  s.replan_from_scratch_s = stats(scratch_s);
  s.replan_over_scratch = stats(ratio_to_scratch);
  s.replan_length_over_scratch = stats(length_ratio);
  s.detour_ratio = stats(detour);
  return s;
}

nlohmann::json StressSummary::to_json() const {
  return {{"schema_version", kCaseResultSchema},
          {"runs", runs},
          {"passed", passed},
          {"route_existed", route_existed},
          {"success_when_route_existed", success_when_route_existed},
          {"no_route_runs", no_route_runs},
          {"no_route_declared", no_route_declared},
          {"no_route_declared_wrongly", no_route_declared_wrongly},
          {"crashes", crashes},
          {"contacts", contacts},
          {"runs_with_contacts", runs_with_contacts},
          {"false_detections", false_detections},
          {"replans", replans},
          {"subproblems_solved", subproblems_solved},
          {"subproblems_reused", subproblems_reused},
          {"detection_latency_s", detection_latency_s.to_json()},
          {"replan_s", replan_s.to_json()},
          {"replan_from_scratch_s", replan_from_scratch_s.to_json()},
          {"replan_over_scratch", replan_over_scratch.to_json()},
          {"replan_length_over_scratch", replan_length_over_scratch.to_json()},
          {"detour_ratio", detour_ratio.to_json()}};
}

}  // namespace snav::eval
