#include "eval/suite.h"

#include <gtest/gtest.h>

#include "eval/suite_check.h"
#include "sgraph/scene_error.h"
#include "test_support.h"

namespace snav::eval {
namespace {

TEST(Suite, SmokeSuiteLoadsWithDefaultsAndPathsResolved) {
  const Suite s = load_suite(test::source_dir() + "/scenes/suites/smoke.yaml");
  EXPECT_EQ(s.name, "smoke");
  ASSERT_EQ(s.cases.size(), 3u);
  EXPECT_EQ(s.cases[0].iterations, 1000);
  EXPECT_EQ(s.cases[1].iterations, 4000);  // a case overrides the defaults
  EXPECT_EQ(s.cases[1].mode, "sgraphs");
  EXPECT_EQ(s.cases[2].expect_status, "NoRoute");
  EXPECT_EQ(s.cases[2].block, std::vector<long>{109});
  EXPECT_NE(s.cases[0].scene.find("/scenes/snav_paper.yaml"), std::string::npos);
  ASSERT_TRUE(s.cases[0].bounds.count("contacts"));
  EXPECT_EQ(*s.cases[0].bounds.at("contacts").max, 0.0);
}

TEST(Suite, RefusesWithLineAndCase) {
  const std::string bad = test::write_temp(
      "bad_suite.yaml", "cases:\n  - {id: x, scene: s.yaml, from: a, to: b, expect: Fine}\n");
  try {
    load_suite(bad);
    FAIL();
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(
        std::string(e.what()).find("bad_suite.yaml:2: case 'x': unknown expected status 'Fine'"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_suite(test::write_temp("empty_suite.yaml", "cases: []\n")), sgraph::SceneError);
}

TEST(SuiteCheck, StatusThenEveryBound) {
  SuiteCase c;
  c.bounds["contacts"] = {std::nullopt, 0.0};
  c.bounds["cross_track_error_m.max"] = {0.0, 0.1};
  nlohmann::json r = {
      {"status", "Success"}, {"contacts", 0}, {"cross_track_error_m", {{"max", 0.05}}}};
  EXPECT_TRUE(check_case(c, r).pass);
  r["cross_track_error_m"]["max"] = 0.2;
  const CaseVerdict v = check_case(c, r);
  EXPECT_FALSE(v.pass);
  EXPECT_EQ(v.message, "metric cross_track_error_m.max = 0.2 above max 0.1");
  r["status"] = "Collision";
  EXPECT_EQ(check_case(c, r).message, "status Collision, expected Success");
  r = {{"status", "Success"}};
  EXPECT_EQ(check_case(c, r).message, "metric contacts is missing from the result");
}

}  // namespace
}  // namespace snav::eval
