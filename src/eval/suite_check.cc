#include "snav/eval/suite_check.h"

#include <sstream>

#include "snav/eval/baseline.h"

namespace snav::eval {

CaseVerdict check_case(const SuiteCase& c, const CaseResult& r,
                       const std::map<std::string, std::string>* baseline) {
  CaseVerdict v;
  auto fail = [&](const std::string& message) {
    v.pass = false;
    v.message = message;
    return v;
  };
  if (r.status != c.expect_status) {
    const std::string expected = c.expect_status ? sim::to_string(*c.expect_status) : "Error";
    std::string m = "status " + r.status_name() + ", expected " + expected;
    if (!r.message.empty()) m += " (" + r.message + ")";
    return fail(m);
  }
  for (const auto& [metric, bound] : c.bounds) {
    const std::optional<nlohmann::json> node = metric_at(r, metric);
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
