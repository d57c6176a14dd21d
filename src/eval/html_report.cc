#include "snav/eval/html_report.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "eval/box_plot.h"
#include "eval/statistics.h"
#include "snav/eval/suite_check.h"
#include "snav/map/map_svg.h"

namespace snav::eval {
namespace {

using map::xml_escape;

std::string fmt(const nlohmann::json* v, const char* f = "%.3f") {
  if (!v || v->is_null()) return "";
  if (v->is_string()) return xml_escape(v->get<std::string>());
  if (!v->is_number()) return "";
  char b[64];
  std::snprintf(b, sizeof b, f, v->get<double>());
  return b;
}

std::string fmt(const std::optional<nlohmann::json>& v, const char* f = "%.3f") {
  return fmt(v ? &*v : nullptr, f);
}

double number_or_nan(const CaseResult& r, const std::string& metric) {
  const std::optional<nlohmann::json> v = metric_at(r, metric);
  return v && v->is_number() ? v->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

/// A provenance field (versions and host) as text.
std::string provenance_field(const nlohmann::json& provenance, const char* key) {
  const auto it = provenance.is_object() ? provenance.find(key) : provenance.end();
  return it == provenance.end() ? "" : fmt(&*it);
}

struct Plotted {
  const char* title;
  const char* metric;
  const char* format;
};
const Plotted kPlots[] = {{"path length / optimum", "ratio_to_optimum", "%.3f"},
                          {"time to goal, s", "time_to_goal_s", "%.1f"},
                          {"max cross-track error, m", "cross_track_error_m.max", "%.3f"},
                          {"planning time, s", "wall.planning_s", "%.3f"},
                          {"BARN score (2 OT)", "metrics.barn_score", "%.3f"},
                          {"RMS jerk, m/s^3", "metrics.linear_jerk_rms", "%.2f"},
                          {"closest approach, m", "metrics.closest_approach_m", "%.3f"}};

const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:24px;color:#222}
table{border-collapse:collapse;margin:8px 0 20px}
th,td{border:1px solid #ccc;padding:3px 8px;font-size:13px;text-align:right}
th{background:#f0f0f0} td.l,th.l{text-align:left}
tr.fail td{background:#fde8e8} .pass{color:#1a7f37} .fail{color:#c62828;font-weight:bold}
.bad{color:#c62828} .media img,.media video{max-width:640px;margin:4px 8px 12px 0;border:1px solid #ccc}
code{font-size:12px}
</style>)";

// Confirms in the page itself that it rendered and its media loaded (headless checks read it).
const char* kScript = R"(<script>
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;
  document.body.setAttribute('data-rendered', 'yes');
  document.body.setAttribute('data-images', ok + '/' + imgs.length);
});
</script>)";

}  // namespace

std::string html_report(const std::vector<CaseResult>& results, const ReportInfo& info) {
  std::size_t passed = 0;
  std::map<std::string, std::vector<const CaseResult*>> by_mode;
  for (const CaseResult& r : results) {
    passed += r.pass;
    by_mode[r.mode.empty() ? "?" : r.mode].push_back(&r);
  }
  const std::size_t failed = results.size() - passed;
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>snav "
      "regression: " +
      xml_escape(info.suite_name) + "</title>\n" + kStyle + "\n" + kScript + "\n</head><body>\n";
  h += "<h1>snav report: <code>" + xml_escape(info.suite_name) + "</code></h1>\n<p>From " +
       xml_escape(info.suite_file) +
       (info.baseline_file.empty() ? ", no baseline"
                                   : ", baseline " + xml_escape(info.baseline_file)) +
       ". snav " + provenance_field(info.provenance, "snav_version") + " on " +
       provenance_field(info.provenance, "host") + ", " + provenance_field(info.provenance, "utc") +
       ".</p>\n";
  h += "<table id=\"summary\"><tr><th class=\"l\">cases</th><th>passed</th><th>failed</th>"
       "<th>missing</th></tr>\n<tr><td class=\"l\">" +
       std::to_string(results.size() + info.missing.size()) + "</td><td class=\"pass\">" +
       std::to_string(passed) + "</td><td class=\"" + (failed ? "fail" : "") + "\">" +
       std::to_string(failed) + "</td><td class=\"" + (info.missing.empty() ? "" : "fail") + "\">" +
       std::to_string(info.missing.size()) + "</td></tr></table>\n";
  if (!info.missing.empty()) {
    h += "<p class=\"bad\">No result for:";
    for (const std::string& id : info.missing) h += " <code>" + xml_escape(id) + "</code>";
    h += "</p>\n";
  }

  if (!info.summary.empty()) {
    h += "<h2>Summary</h2>\n<table id=\"figures\">\n";
    for (const auto& [k, v] : info.summary)
      h += "<tr><td class=\"l\">" + xml_escape(k) + "</td><td>" + xml_escape(v) + "</td></tr>\n";
    h += "</table>\n";
  }

  // By mode: counts and medians; the same numbers the plots show.
  h += "<h2>By mode</h2>\n<table id=\"modes\"><tr><th class=\"l\">mode</th><th>cases</th>"
       "<th>passed</th><th>reached goal</th>";
  for (const Plotted& p : kPlots) h += "<th>median " + std::string(p.title) + "</th>";
  h += "</tr>\n";
  std::vector<BoxPanel> panels;
  for (const Plotted& p : kPlots) panels.push_back({p.title, {}, p.format});
  for (const auto& [mode, rs] : by_mode) {
    std::size_t ok = 0, reached = 0;
    for (const CaseResult* r : rs) {
      ok += r->pass;
      reached += r->succeeded();
    }
    h += "<tr><td class=\"l\">" + xml_escape(mode) + "</td><td>" + std::to_string(rs.size()) +
         "</td><td>" + std::to_string(ok) + "</td><td>" + std::to_string(reached) + "</td>";
    for (std::size_t k = 0; k < std::size(kPlots); ++k) {
      BoxSeries s{mode, {}};
      for (const CaseResult* r : rs) {
        // Time to goal only means something for runs that got there, the simulation's
        // metrics only for runs that were driven.
        const std::string status = r->status_name(), metric = kPlots[k].metric;
        if (metric == "time_to_goal_s" && status != "Success") continue;
        if ((metric == "cross_track_error_m.max" || metric.rfind("metrics.", 0) == 0) &&
            (status == "NoRoute" || status == "PlanFailed" || status == "Error"))
          continue;
        const double x = number_or_nan(*r, kPlots[k].metric);
        if (std::isfinite(x)) s.values.push_back(x);
      }
      const nlohmann::json med =
          s.values.empty() ? nlohmann::json() : nlohmann::json(quantile(s.values, 0.5));
      h += "<td>" + fmt(&med, kPlots[k].format) + "</td>";
      panels[k].series.push_back(s);
    }
    h += "</tr>\n";
  }
  h += "</table>\n<div id=\"plots\">\n" + box_plot_svg(panels, "metric distributions per mode", 2) +
       "</div>\n";

  // The failed cases first, with what was rendered of them.
  h += "<h2>Failed cases</h2>\n";
  if (failed == 0) h += "<p class=\"pass\">None.</p>\n";
  for (const CaseResult& r : results) {
    if (r.pass) continue;
    const std::string& id = r.case_id;
    h += "<h3 id=\"fail-" + xml_escape(id) + "\"><code>" + xml_escape(id) +
         "</code></h3>\n<p class=\"bad\">" + xml_escape(r.failure) + "</p>\n";
    const std::map<std::string, std::string>& media = r.media;
    h += "<div class=\"media\">";
    if (media.count("summary"))
      h += "<img alt=\"summary of " + xml_escape(id) + "\" src=\"" +
           xml_escape(media.at("summary")) + "\">";
    if (media.count("plan"))
      h += "<img alt=\"plan of " + xml_escape(id) + "\" src=\"" + xml_escape(media.at("plan")) +
           "\">";
    if (media.count("timeline"))
      h += "<img alt=\"speed and clearance of " + xml_escape(id) + "\" src=\"" +
           xml_escape(media.at("timeline")) + "\">";
    if (media.count("trajectory"))
      h += "<p><a href=\"" + xml_escape(media.at("trajectory")) + "\">trajectory</a></p>";
    if (media.count("video"))
      h += "<video controls preload=\"metadata\" src=\"" + xml_escape(media.at("video")) +
           "\"></video>";
    if (media.empty()) h += "<p>Nothing rendered (run with --render failures or all).</p>";
    h += "</div>\n";
  }

  // Every case.
  h += "<h2>All cases</h2>\n<table id=\"cases\"><tr><th class=\"l\">case</th><th class=\"l\">"
       "mode</th><th class=\"l\">status</th><th class=\"l\">verdict</th><th>planned m</th>"
       "<th>/ optimum</th><th>time to goal s</th><th>BARN</th><th>RMS jerk</th>"
       "<th>closest m</th><th>max xte m</th><th>contacts</th>"
       "<th>planning s</th><th class=\"l\">against baseline</th></tr>\n";
  for (const CaseResult& r : results) {
    const bool ok = r.pass;
    std::string base;
    if (r.baseline) {
      for (const MetricDelta& d : *r.baseline) {
        if (d.value == d.baseline && d.ok) continue;
        base += std::string(d.ok ? "" : "<b class=\"bad\">") + xml_escape(d.metric) + " " +
                xml_escape(d.value) + " (was " + xml_escape(d.baseline) + ")" +
                (d.ok ? "" : "</b>") + "<br>";
      }
      if (base.empty()) base = "same";
    }
    h += std::string("<tr class=\"") + (ok ? "pass" : "fail") + "\"><td class=\"l\"><code>" +
         xml_escape(r.case_id) + "</code></td><td class=\"l\">" + xml_escape(r.mode) +
         "</td><td class=\"l\">" + xml_escape(r.status_name()) + "</td><td class=\"l " +
         (ok ? "pass" : "fail") + "\">" + (ok ? "pass" : "FAIL: " + xml_escape(r.failure)) +
         "</td><td>" +
         fmt(metric_at(r, "planned_length_m")) + "</td><td>" +
         fmt(metric_at(r, "ratio_to_optimum"), "%.4f") + "</td><td>" +
         fmt(metric_at(r, "time_to_goal_s"), "%.2f") + "</td><td>" +
         fmt(metric_at(r, "metrics.barn_score"), "%.3f") + "</td><td>" +
         fmt(metric_at(r, "metrics.linear_jerk_rms"), "%.2f") + "</td><td>" +
         fmt(metric_at(r, "metrics.closest_approach_m"), "%.3f") + "</td><td>" +
         fmt(metric_at(r, "cross_track_error_m.max")) + "</td><td>" +
         fmt(metric_at(r, "contacts"), "%.0f") + "</td><td>" +
         fmt(metric_at(r, "wall.planning_s")) + "</td><td class=\"l\">" + base + "</td></tr>\n";
  }
  h += "</table>\n</body></html>\n";
  return h;
}

}  // namespace snav::eval
