#include "snav/eval/baseline.h"

#include <gtest/gtest.h>

#include "snav/sgraph/scene_error.h"
#include "test_support.h"
#include "eval/case_result_support.h"

namespace snav::eval {
namespace {

SuiteCase with_defaults(const std::string& id) {
  SuiteCase c;
  c.id = id;
  c.tolerances = default_tolerances();
  return c;
}

TEST(Baseline, TextRoundTripsSortedWithoutNoise) {
  const SuiteCase c = with_defaults("b-case");
  const nlohmann::json r = {{"status", "Success"},
                            {"planned_length_m", 12.3456789012},
                            {"contacts", 0},
                            {"cross_track_error_m", {{"max", 0.05}, {"rms", 0.01}}},
                            {"wall", {{"planning_s", 0.3}}}};
  Baseline b;
  b["b-case"] = baseline_entry(c, test::result_of(r));
  b["a-case"] = {{"status", "NoRoute"}};
  const std::string text = baseline_text("s", b);
  EXPECT_EQ(text.find("wall"), std::string::npos);  // wall times are noise, never recorded
  EXPECT_LT(text.find("a-case status NoRoute"), text.find("b-case contacts 0"));
  EXPECT_NE(text.find("b-case planned_length_m 12.3456789\n"), std::string::npos);
  EXPECT_NE(text.find("b-case cross_track_error_m.max 0.05\n"), std::string::npos);
  const Baseline back = read_baseline(test::write_temp("rt.baseline", text));
  EXPECT_EQ(back, b);
}

TEST(Baseline, ComparesEachMetricWithinItsTolerance) {
  const SuiteCase c = with_defaults("x");
  const std::map<std::string, std::string> was = {
      {"status", "Success"}, {"contacts", "0"}, {"time_to_goal_s", "30"}};
  nlohmann::json r = {{"status", "Success"}, {"contacts", 0}, {"time_to_goal_s", 31.9}};
  for (const MetricDelta& d : compare_to_baseline(c, test::result_of(r), was)) EXPECT_TRUE(d.ok) << d.message;
  r["time_to_goal_s"] = 32.1;  // beyond 0.5 + 5% of 30 = 2.0 s
  r["contacts"] = 1;
  int bad = 0;
  for (const MetricDelta& d : compare_to_baseline(c, test::result_of(r), was)) bad += !d.ok;
  EXPECT_EQ(bad, 2);
  r = {{"status", "Collision"}, {"contacts", 0}};
  const std::vector<MetricDelta> ds = compare_to_baseline(c, test::result_of(r), was);
  bool status_bad = false, missing_bad = false;
  for (const MetricDelta& d : ds) {
    status_bad |=
        d.metric == "status" && !d.ok && d.message == "status Collision, baseline Success";
    missing_bad |= d.metric == "time_to_goal_s" && !d.ok;
  }
  EXPECT_TRUE(status_bad);
  EXPECT_TRUE(missing_bad);
}

TEST(Baseline, RefusesBadLinesWithTheirNumber) {
  const std::string p = test::write_temp("bad.baseline", "# header\na status Success\na status\n");
  try {
    read_baseline(p);
    FAIL();
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.baseline:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_baseline(test::write_temp("dup.baseline", "a s 1\na s 2\n")),
               sgraph::SceneError);
  EXPECT_THROW(read_baseline("/nonexistent/x.baseline"), sgraph::SceneError);
}

}  // namespace
}  // namespace snav::eval
