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

double number_or_nan(const nlohmann::json& r, const std::string& metric) {
  const nlohmann::json* v = metric_at(r, metric);
  return v && v->is_number() ? v->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

struct Plotted {
  const char* title;
  const char* metric;
  const char* format;
};
const Plotted kPlots[] = {{"path length / optimum", "ratio_to_optimum", "%.3f"},
                          {"time to goal, s", "time_to_goal_s", "%.1f"},
                          {"max cross-track error, m", "cross_track_error_m.max", "%.3f"},
                          {"planning time, s", "wall.planning_s", "%.3f"}};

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

std::string html_report(const std::vector<nlohmann::json>& results, const ReportInfo& info) {
  std::size_t passed = 0;
  std::map<std::string, std::vector<const nlohmann::json*>> by_mode;
  for (const nlohmann::json& r : results) {
    passed += r.value("pass", false);
    by_mode[r.value("mode", "?")].push_back(&r);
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
       ". snav " + fmt(metric_at(info.provenance, "snav_version")) + " on " +
       fmt(metric_at(info.provenance, "host")) + ", " + fmt(metric_at(info.provenance, "utc")) +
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
    for (const nlohmann::json* r : rs) {
      ok += r->value("pass", false);
      reached += r->value("status", "") == "Success";
    }
    h += "<tr><td class=\"l\">" + xml_escape(mode) + "</td><td>" + std::to_string(rs.size()) +
         "</td><td>" + std::to_string(ok) + "</td><td>" + std::to_string(reached) + "</td>";
    for (std::size_t k = 0; k < std::size(kPlots); ++k) {
      BoxSeries s{mode, {}};
      for (const nlohmann::json* r : rs) {
        // Time to goal only means something for runs that got there, the simulation's
        // metrics only for runs that were driven.
        const std::string status = r->value("status", ""), metric = kPlots[k].metric;
        if (metric == "time_to_goal_s" && status != "Success") continue;
        if (metric == "cross_track_error_m.max" &&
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
  for (const nlohmann::json& r : results) {
    if (r.value("pass", false)) continue;
    const std::string id = r.value("case", "");
    h += "<h3 id=\"fail-" + xml_escape(id) + "\"><code>" + xml_escape(id) +
         "</code></h3>\n<p class=\"bad\">" + xml_escape(r.value("failure", "")) + "</p>\n";
    const nlohmann::json media = r.value("media", nlohmann::json::object());
    h += "<div class=\"media\">";
    if (media.contains("summary"))
      h += "<img alt=\"summary of " + xml_escape(id) + "\" src=\"" +
           xml_escape(media["summary"].get<std::string>()) + "\">";
    if (media.contains("plan"))
      h += "<img alt=\"plan of " + xml_escape(id) + "\" src=\"" +
           xml_escape(media["plan"].get<std::string>()) + "\">";
    if (media.contains("video"))
      h += "<video controls preload=\"metadata\" src=\"" +
           xml_escape(media["video"].get<std::string>()) + "\"></video>";
    if (media.empty()) h += "<p>Nothing rendered (run with --render failures or all).</p>";
    h += "</div>\n";
  }

  // Every case.
  h += "<h2>All cases</h2>\n<table id=\"cases\"><tr><th class=\"l\">case</th><th class=\"l\">"
       "mode</th><th class=\"l\">status</th><th class=\"l\">verdict</th><th>planned m</th>"
       "<th>/ optimum</th><th>time to goal s</th><th>max xte m</th><th>contacts</th>"
       "<th>planning s</th><th class=\"l\">against baseline</th></tr>\n";
  for (const nlohmann::json& r : results) {
    const bool ok = r.value("pass", false);
    std::string base;
    if (r.contains("baseline") && r["baseline"].is_array()) {
      for (const nlohmann::json& d : r["baseline"]) {
        if (d.value("value", "") == d.value("baseline", "") && d.value("ok", true)) continue;
        base += std::string(d.value("ok", true) ? "" : "<b class=\"bad\">") +
                xml_escape(d.value("metric", "")) + " " + xml_escape(d.value("value", "-")) +
                " (was " + xml_escape(d.value("baseline", "-")) + ")" +
                (d.value("ok", true) ? "" : "</b>") + "<br>";
      }
      if (base.empty()) base = "same";
    }
    h += std::string("<tr class=\"") + (ok ? "pass" : "fail") + "\"><td class=\"l\"><code>" +
         xml_escape(r.value("case", "")) + "</code></td><td class=\"l\">" +
         xml_escape(r.value("mode", "")) + "</td><td class=\"l\">" +
         xml_escape(r.value("status", "")) + "</td><td class=\"l " + (ok ? "pass" : "fail") +
         "\">" + (ok ? "pass" : "FAIL: " + xml_escape(r.value("failure", ""))) + "</td><td>" +
         fmt(metric_at(r, "planned_length_m")) + "</td><td>" +
         fmt(metric_at(r, "ratio_to_optimum"), "%.4f") + "</td><td>" +
         fmt(metric_at(r, "time_to_goal_s"), "%.2f") + "</td><td>" +
         fmt(metric_at(r, "cross_track_error_m.max")) + "</td><td>" +
         fmt(metric_at(r, "contacts"), "%.0f") + "</td><td>" +
         fmt(metric_at(r, "wall.planning_s")) + "</td><td class=\"l\">" + base + "</td></tr>\n";
  }
  h += "</table>\n</body></html>\n";
  return h;
}

}  // namespace snav::eval
