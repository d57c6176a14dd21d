#include "snav/harness/campaign_report.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "snav/eval/baseline.h"
#include "snav/eval/html_report.h"
#include "snav/eval/junit_report.h"
#include "snav/eval/result_store.h"
#include "snav/harness/map_summary.h"
#include "snav/os/output_file.h"

namespace snav::harness {

std::string media_folder(const std::string& case_id) {
  std::string s = case_id;
  for (char& ch : s)
    if (ch == '/' || ch == '\\' || ch == ' ') ch = '_';
  return "media/" + s;
}

nlohmann::json campaign_document(const std::string& out, const CampaignTally& tally) {
  nlohmann::json cases = nlohmann::json::array();
  // results.jsonl is in suite order once the campaign is finished; read it as lines to keep it.
  std::map<std::string, std::vector<double>> barn, ttg, jerk, closest;
  std::map<std::string, std::size_t> runs;
  const std::map<std::string, eval::CaseResult> by_id = eval::read_results(out + "/results.jsonl");
  std::vector<const eval::CaseResult*> ordered;
  {
    std::ifstream in(out + "/results.jsonl");
    std::string line;
    while (std::getline(in, line)) {
      const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (!j.is_object() || !j.contains("case") || !j["case"].is_string()) continue;
      if (const auto it = by_id.find(j["case"].get<std::string>()); it != by_id.end())
        ordered.push_back(&it->second);
    }
  }
  for (const eval::CaseResult* r : ordered) {
    cases.push_back(r->to_json());
    ++runs[r->mode];
    if (!r->metrics) continue;
    const eval::RunMetrics& m = *r->metrics;
    if (m.barn_score) barn[r->mode].push_back(*m.barn_score);
    if (m.time_to_goal_s) ttg[r->mode].push_back(*m.time_to_goal_s);
    jerk[r->mode].push_back(m.linear_jerk_rms);
    closest[r->mode].push_back(m.closest_approach_m);
  }
  const auto median = [](std::vector<double> v) -> nlohmann::json {
    if (v.empty()) return nullptr;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
  };
  nlohmann::json modes = nlohmann::json::object();
  for (const auto& [mode, n] : runs)
    modes[mode] = {{"cases", n},
                   {"median_barn_score", median(barn[mode])},
                   {"median_time_to_goal_s", median(ttg[mode])},
                   {"median_linear_jerk_rms", median(jerk[mode])},
                   {"median_closest_approach_m", median(closest[mode])}};
  return {{"out", out},
          {"passed", tally.passed},
          {"failed", tally.failed},
          {"missing", tally.missing},
          {"clean", tally.clean()},
          {"files",
           {{"results", out + "/results.jsonl"},
            {"junit", out + "/junit.xml"},
            {"report", out + "/report/index.html"}}},
          {"modes", modes},
          {"cases", cases}};
}

CampaignTally finish_campaign(const eval::Suite& suite,
                              const std::vector<const eval::SuiteCase*>& cases,
                              const std::map<std::string, eval::CaseResult>& results,
                              const CampaignOutput& o) {
  std::vector<eval::CaseResult> ordered;
  std::vector<std::string> missing;
  std::string lines;
  for (const eval::SuiteCase* c : cases) {
    auto it = results.find(c->id);
    if (it == results.end()) {
      missing.push_back(c->id);
      continue;
    }
    ordered.push_back(it->second);
    lines += it->second.to_json().dump() + "\n";
  }
  // The same whole lines, now in suite order (a parallel run appends them as they finish).
  os::write_file_atomic(o.out + "/results.jsonl", lines);
  os::write_file_atomic(o.out + "/junit.xml", eval::junit_xml(suite.name, ordered, missing));

  eval::ReportInfo info;
  info.suite_name = suite.name;
  info.suite_file = suite.file;
  info.baseline_file = o.baseline;
  info.missing = missing;
  info.summary = o.summary;
  info.provenance = provenance_json();
  char utc[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(utc, sizeof utc, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  info.provenance["utc"] = utc;
  os::make_folder(o.out + "/report");
  os::write_file_atomic(o.out + "/report/index.html", eval::html_report(ordered, info));

  if (o.update_baseline && !o.baseline.empty()) {
    eval::Baseline b;
    if (std::filesystem::exists(o.baseline)) b = eval::read_baseline(o.baseline);
    std::map<std::string, const eval::SuiteCase*> in_suite;
    for (const eval::SuiteCase& c : suite.cases) in_suite[c.id] = &c;
    for (auto it = b.begin(); it != b.end();)
      it = in_suite.count(it->first) ? std::next(it) : b.erase(it);  // cases no longer run
    for (const eval::SuiteCase* c : cases)
      if (auto it = results.find(c->id); it != results.end())
        b[c->id] = eval::baseline_entry(*c, it->second);
    // An update in place: the baseline read above, rewritten.
    os::write_file_atomic(o.baseline, eval::baseline_text(suite.name, b), os::InPlace::Allowed);
    std::fprintf(stderr, "baseline %s rewritten (%zu cases)\n", o.baseline.c_str(), b.size());
  }

  CampaignTally tally;
  for (const eval::CaseResult& r : ordered) tally.failed += !r.pass;
  tally.passed = ordered.size() - tally.failed;
  tally.missing = missing.size();
  std::printf("%zu passed, %zu failed", tally.passed, tally.failed);
  if (tally.missing) std::printf(", %zu missing", tally.missing);
  std::printf("; report %s/report/index.html\n", o.out.c_str());
  return tally;
}

}  // namespace snav::harness
