#include "snav/eval/junit_report.h"

#include <cstdio>

#include "snav/map/map_svg.h"

namespace snav::eval {

std::string junit_xml(const std::string& suite_name, const std::vector<CaseResult>& results,
                      const std::vector<std::string>& missing) {
  using map::xml_escape;
  std::string body;
  int failures = 0;
  double total = 0;
  for (const CaseResult& r : results) {
    const double seconds = r.wall ? r.wall->total() : 0;
    total += seconds;
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", seconds);
    body += "  <testcase classname=\"" + xml_escape(suite_name) + "\" name=\"" +
            xml_escape(r.case_id) + "\" time=\"" + t + "\"";
    if (!r.pass) {
      ++failures;
      body += "><failure message=\"" + xml_escape(r.failure) + "\">" +
              xml_escape(r.message) + "</failure></testcase>\n";
    } else {
      body += "/>\n";
    }
  }
  for (const std::string& id : missing)
    body += "  <testcase classname=\"" + xml_escape(suite_name) + "\" name=\"" + xml_escape(id) +
            "\"><error message=\"no result: the case was not run or its shard is missing\"/>"
            "</testcase>\n";
  char t[32];
  std::snprintf(t, sizeof t, "%.3f", total);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"" + xml_escape(suite_name) +
         "\" tests=\"" + std::to_string(results.size() + missing.size()) + "\" failures=\"" +
         std::to_string(failures) + "\" errors=\"" + std::to_string(missing.size()) + "\" time=\"" +
         t + "\">\n" + body + "</testsuite>\n";
}

}  // namespace snav::eval
