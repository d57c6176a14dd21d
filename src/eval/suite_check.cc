#include "snav/eval/suite_check.h"

#include <sstream>

#include "snav/eval/baseline.h"

namespace snav::eval {

const nlohmann::json* metric_at(const nlohmann::json& r, const std::string& dotted) {
  const nlohmann::json* node = &r;
  std::stringstream ss(dotted);
  std::string part;
  while (node && std::getline(ss, part, '.'))
    node = node->is_object() && node->contains(part) ? &(*node)[part] : nullptr;
  return node;
}

CaseVerdict check_case(const SuiteCase& c, const nlohmann::json& r,
                       const std::map<std::string, std::string>* baseline) {
  CaseVerdict v;
  auto fail = [&](const std::string& message) {
    v.pass = false;
    v.message = message;
    return v;
  };
  const std::string status = r.value("status", "");
  if (status != c.expect_status) {
    std::string m = "status " + status + ", expected " + c.expect_status;
    if (r.contains("message") && r["message"].is_string() &&
        !r["message"].get<std::string>().empty())
      m += " (" + r["message"].get<std::string>() + ")";
    return fail(m);
  }
  for (const auto& [metric, bound] : c.bounds) {
    const nlohmann::json* node = metric_at(r, metric);
    // null: written, but not measured in this run (a speed ratio with no straight stretch).
    if (node && node->is_null()) continue;
    if (!node || !node->is_number())
      return fail("metric " + metric + " is missing from the result");
    const double x = node->get<double>();
    std::ostringstream msg;
    if (bound.min && x < *bound.min)
      msg << "metric " << metric << " = " << x << " below min " << *bound.min;
    if (bound.max && x > *bound.max)
      msg << "metric " << metric << " = " << x << " above max " << *bound.max;
    if (!msg.str().empty()) return fail(msg.str());
  }
  if (baseline)
    for (const MetricDelta& d : compare_to_baseline(c, r, *baseline))
      if (!d.ok) return fail(d.message);
  return v;
}

}  // namespace snav::eval
