// JUnit, HTML report and progress line of a regression campaign.
#include <gtest/gtest.h>

#include "snav/eval/html_report.h"
#include "snav/eval/junit_report.h"
#include "snav/eval/progress.h"
#include "eval/case_result_support.h"

namespace snav::eval {
namespace {

std::vector<nlohmann::json> two_results() {
  return {
      {{"case", "ok<1>"},
       {"pass", true},
       {"mode", "sps"},
       {"status", "Success"},
       {"ratio_to_optimum", 1.01},
       {"time_to_goal_s", 30.0},
       {"cross_track_error_m", {{"max", 0.04}}},
       {"wall", {{"planning_s", 0.25}, {"simulation_s", 0.5}}}},
      {{"case", "bad"},
       {"pass", false},
       {"mode", "irrt"},
       {"status", "Collision"},
       {"failure", "status Collision, expected Success"},
       {"media", {{"summary", "media/bad/summary.png"}, {"video", "media/bad/run.mp4"}}},
       {"baseline",
        {{{"metric", "status"}, {"value", "Collision"}, {"baseline", "Success"}, {"ok", false}}}},
       {"wall", {{"planning_s", 0.1}}}}};
}

std::vector<CaseResult> results_of(const std::vector<nlohmann::json>& docs) {
  std::vector<CaseResult> out;
  for (const nlohmann::json& d : docs) out.push_back(test::result_of(d));
  return out;
}

TEST(JunitReport, OneTestcasePerCaseMissingAsErrors) {
  const std::string x = junit_xml("s&t", results_of(two_results()), {"lost"});
  EXPECT_NE(x.find("<testsuite name=\"s&amp;t\" tests=\"3\" failures=\"1\" errors=\"1\""),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("name=\"ok&lt;1&gt;\" time=\"0.750\"/>"), std::string::npos) << x;
  EXPECT_NE(x.find("<failure message=\"status Collision, expected Success\">"), std::string::npos);
  EXPECT_NE(x.find("name=\"lost\"><error message="), std::string::npos);
}

TEST(HtmlReport, SummaryPlotsFailuresWithMediaAndEveryCase) {
  ReportInfo info;
  info.suite_name = "demo";
  info.missing = {"lost"};
  const std::string h = html_report(results_of(two_results()), info);
  EXPECT_NE(h.find("<table id=\"summary\">"), std::string::npos);
  EXPECT_NE(h.find("<svg"), std::string::npos);
  EXPECT_NE(h.find("path length / optimum"), std::string::npos);
  EXPECT_NE(h.find("<img alt=\"summary of bad\" src=\"media/bad/summary.png\">"),
            std::string::npos);
  EXPECT_NE(h.find("<video controls preload=\"metadata\" src=\"media/bad/run.mp4\">"),
            std::string::npos);
  EXPECT_NE(h.find("<code>ok&lt;1&gt;</code>"), std::string::npos);  // escaped
  EXPECT_NE(h.find("status Collision (was Success)"), std::string::npos);
  EXPECT_NE(h.find("<code>lost</code>"), std::string::npos);
  // Self-contained: nothing is fetched from elsewhere.
  EXPECT_EQ(h.find("src=\"http"), std::string::npos);
  EXPECT_EQ(h.find("href=\"http"), std::string::npos);
}

TEST(Progress, BarCountsAndTimeLeft) {
  EXPECT_EQ(Progress::bar(3, 12, 1, 30, 8),
            "[##......] 3/12  2 pass  1 FAIL  0:30 elapsed  ~1:30 left");
  EXPECT_EQ(Progress::bar(12, 12, 0, 3725, 4), "[####] 12/12  12 pass  0 FAIL  1:02:05 elapsed");
}

}  // namespace
}  // namespace snav::eval
