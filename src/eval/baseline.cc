#include "snav/eval/baseline.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "snav/eval/suite_check.h"
#include "snav/os/input_file.h"
#include "snav/sgraph/scene_error.h"

namespace snav::eval {
namespace {

std::string format_value(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v.get<double>());
  return b;
}

bool parse_number(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && !s.empty() && std::isfinite(out);
}

}  // namespace

Baseline read_baseline(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw sgraph::SceneError({path, 0}, "baseline", "cannot be read",
                             "check the path, or write one with --update-baseline");
  std::istringstream in;
  try {
    in.str(os::read_input_file(path, "baseline"));
  } catch (const os::InputFileError& e) {
    throw sgraph::SceneError({path, 0}, "baseline", e.reason());
  }
  Baseline b;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string id, metric, value, extra;
    if (!(ss >> id >> metric >> value) || (ss >> extra))
      throw sgraph::SceneError({path, n}, "baseline", "a line must be `<case> <metric> <value>`",
                               "rewrite the file with --update-baseline");
    if (!b[id].emplace(metric, value).second)
      throw sgraph::SceneError({path, n}, "baseline",
                               "case '" + id + "' has metric '" + metric + "' twice",
                               "keep one line per case and metric");
  }
  return b;
}

std::vector<std::string> baseline_metrics(const SuiteCase& c) {
  std::vector<std::string> out = {"status"};
  for (const auto& [metric, tol] : c.tolerances) out.push_back(metric);
  return out;
}

std::map<std::string, std::string> baseline_entry(const SuiteCase& c, const CaseResult& r) {
  std::map<std::string, std::string> out;
  for (const std::string& metric : baseline_metrics(c))
    if (const std::optional<nlohmann::json> v = metric_at(r, metric);
        v && (v->is_number() || v->is_string()))
      out[metric] = format_value(*v);
  return out;
}

std::string baseline_text(const std::string& suite_name, const Baseline& b) {
  std::string out = "# snav regression baseline of suite '" + suite_name +
                    "': <case> <metric> <value>, one per line.\n"
                    "# Rewritten by `snav regress SUITE --baseline FILE --update-baseline`.\n";
  for (const auto& [id, metrics] : b)
    for (const auto& [metric, value] : metrics) out += id + " " + metric + " " + value + "\n";
  return out;
}

std::vector<MetricDelta> compare_to_baseline(const SuiteCase& c, const CaseResult& r,
                                             const std::map<std::string, std::string>& entry) {
  std::vector<MetricDelta> out;
  const std::map<std::string, std::string> now = baseline_entry(c, r);
  std::set<std::string> metrics;
  for (const auto& kv : entry) metrics.insert(kv.first);
  for (const auto& kv : now) metrics.insert(kv.first);
  for (const std::string& metric : metrics) {
    MetricDelta d;
    d.metric = metric;
    const auto was = entry.find(metric), is = now.find(metric);
    d.baseline = was == entry.end() ? "" : was->second;
    d.value = is == now.end() ? "" : is->second;
    const auto tol = c.tolerances.find(metric);
    if (metric != "status" && tol == c.tolerances.end()) {
      out.push_back(d);  // recorded by an older suite, no longer compared
      continue;
    }
    if (was == entry.end()) {
      d.message = "metric " + metric + " has no baseline";  // new: reported, not a failure
    } else if (is == now.end()) {
      d.ok = false;
      d.message = "metric " + metric + " is missing, baseline " + d.baseline;
    } else if (metric == "status") {
      d.ok = d.value == d.baseline;
      if (!d.ok) d.message = "status " + d.value + ", baseline " + d.baseline;
    } else {
      double x = 0, b = 0;
      if (!parse_number(d.value, x) || !parse_number(d.baseline, b)) {
        d.ok = d.value == d.baseline;
      } else {
        const double allowed = tol->second.abs + tol->second.rel * std::abs(b);
        d.ok = std::abs(x - b) <= allowed + 1e-12;
      }
      if (!d.ok) {
        std::ostringstream m;
        m << "metric " << metric << " = " << d.value << ", baseline " << d.baseline
          << " (tolerance abs " << tol->second.abs << " + rel " << tol->second.rel << ")";
        d.message = m.str();
      }
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace snav::eval
