#include "eval/suite_check.h"

#include <sstream>

namespace snav::eval {

CaseVerdict check_case(const SuiteCase& c, const nlohmann::json& r) {
  CaseVerdict v;
  const std::string status = r.value("status", "");
  if (status != c.expect_status) {
    v.pass = false;
    v.message = "status " + status + ", expected " + c.expect_status;
    return v;
  }
  for (const auto& [metric, bound] : c.bounds) {
    const nlohmann::json* node = &r;
    std::stringstream ss(metric);
    std::string part;
    while (node && std::getline(ss, part, '.'))
      node = node->contains(part) ? &(*node)[part] : nullptr;
    if (!node || !node->is_number()) {
      v.pass = false;
      v.message = "metric " + metric + " is missing from the result";
      return v;
    }
    const double x = node->get<double>();
    std::ostringstream msg;
    if (bound.min && x < *bound.min)
      msg << "metric " << metric << " = " << x << " below min " << *bound.min;
    if (bound.max && x > *bound.max)
      msg << "metric " << metric << " = " << x << " above max " << *bound.max;
    if (!msg.str().empty()) {
      v.pass = false;
      v.message = msg.str();
      return v;
    }
  }
  return v;
}

}  // namespace snav::eval
