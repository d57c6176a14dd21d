#include "snav/eval/stress_summary.h"

#include <gtest/gtest.h>
#include "eval/case_result_support.h"

namespace snav::eval {
namespace {

nlohmann::json run(const std::string& status, bool route, int contacts = 0, int false_det = 0) {
  return {{"status", status},
          {"route_existed", route},
          {"contacts", contacts},
          {"pass", true},
          {"perception",
           {{"false_detections", false_det},
            {"detections", {{{"latency_s", 0.2}}}},
            {"replans", {{{"solved", 3}, {"reused", 1}, {"status", "Success"}}}}}},
          {"wall", {{"replan_s", {0.01}}, {"replan_from_scratch_s", {0.04}}}},
          {"detour", {{"ratio", 1.2}}}};
}

TEST(StressVerdict, RouteDecidesTheStatusAndNothingMayTouch) {
  EXPECT_TRUE(stress_verdict(test::result_of(run("Success", true))).pass);
  EXPECT_TRUE(stress_verdict(test::result_of(run("NoRoute", false))).pass);
  EXPECT_EQ(stress_verdict(test::result_of(run("NoRoute", true))).message.rfind("status NoRoute though a route", 0),
            0u);
  EXPECT_EQ(stress_verdict(test::result_of(run("Success", false))).message,
            "status Success though no route existed");
  EXPECT_EQ(stress_verdict(test::result_of(run("Success", true, 2))).message, "2 contact(s)");
  EXPECT_EQ(stress_verdict(test::result_of(run("Success", true, 0, 1))).message, "1 false detection(s)");
  EXPECT_EQ(stress_verdict(test::result_of(run("SimUnstable", true))).message.rfind("crashed: SimUnstable", 0), 0u);
  EXPECT_FALSE(stress_verdict(test::result_of(run("Stuck", true))).pass);
}

TEST(StressSummary, CountsAndStatistics) {
  const nlohmann::json s =
      stress_summary({test::result_of(run("Success", true)), test::result_of(run("NoRoute", true)),
                      test::result_of(run("NoRoute", false)), test::result_of(run("Error", true))})
          .to_json();
  EXPECT_EQ(s["runs"], 4);
  EXPECT_EQ(s["route_existed"], 3);
  EXPECT_NEAR(s["success_when_route_existed"].get<double>(), 1.0 / 3, 1e-12);
  EXPECT_EQ(s["no_route_declared"], 1);
  EXPECT_EQ(s["no_route_declared_wrongly"], 1);
  EXPECT_EQ(s["crashes"], 1);
  EXPECT_EQ(s["replans"], 4);
  EXPECT_EQ(s["subproblems_reused"], 4);
  EXPECT_NEAR(s["replan_over_scratch"]["median"].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(s["detour_ratio"]["max"].get<double>(), 1.2, 1e-12);
  EXPECT_EQ(stress_summary({}).detour_ratio.n, 0u);
}

}  // namespace
}  // namespace snav::eval
