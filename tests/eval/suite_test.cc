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
  ASSERT_EQ(s.cases.size(), 4u);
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

std::string suite_with(const std::string& cases) {
  return "defaults: {scene: " + test::source_dir() + "/scenes/snav_paper.yaml, robot: r.urdf}\n" +
         "cases:\n" + cases;
}

TEST(Suite, RandomPairsAndModesExpandReproducibly) {
  const std::string path = test::write_temp(
      "random_suite.yaml",
      suite_with("  - {id: rnd, random: {count: 4, seed: 9, clearance: 0.4}, seed: 50,"
                 " modes: [sps, irrt]}\n  - {id: fixed, from: lab, to: office}\n"));
  const Suite a = load_suite(path), b = load_suite(path);
  ASSERT_EQ(a.cases.size(), 9u);
  EXPECT_EQ(a.cases[0].id, "rnd-000/sps");
  EXPECT_EQ(a.cases[4].id, "rnd-000/irrt");
  EXPECT_EQ(a.cases[3].id, "rnd-003/sps");
  EXPECT_EQ(a.cases[0].from, a.cases[4].from);  // the same pairs in each mode
  EXPECT_EQ(a.cases[4].mode, "irrt");
  EXPECT_EQ(a.cases[1].seed, 51u);  // each pair its own planner seed
  EXPECT_NE(a.cases[0].from, a.cases[1].from);
  EXPECT_NE(a.cases[0].from, a.cases[0].to);
  for (std::size_t k = 0; k < a.cases.size(); ++k) {
    EXPECT_EQ(a.cases[k].from, b.cases[k].from);
    EXPECT_EQ(a.cases[k].to, b.cases[k].to);
  }
  // Another seed, other pairs.
  const Suite c = load_suite(test::write_temp(
      "random_suite2.yaml", suite_with("  - {id: rnd, random: {count: 4, seed: 10}}\n")));
  EXPECT_NE(c.cases[0].from, a.cases[0].from);
}

TEST(Suite, DoorEventsAndTolerances) {
  const Suite s = load_suite(test::write_temp(
      "doors_suite.yaml",
      suite_with("  - id: d\n    from: kitchen\n    to: lounge\n"
                 "    doors: [{id: 109, close_at: 0, open_at: 12}, {id: 102, close_within: 2.5}]\n"
                 "    replan: false\n"
                 "    tolerances: {planned_length_m: {rel: 0.1}, contacts: ignore,"
                 " plan.samples: {abs: 10}}\n")));
  const SuiteCase& c = s.cases.at(0);
  ASSERT_EQ(c.doors.size(), 3u);
  EXPECT_EQ(c.doors[0].door, 109);
  EXPECT_TRUE(c.doors[0].closed);
  EXPECT_DOUBLE_EQ(c.doors[1].time, 12.0);
  EXPECT_FALSE(c.doors[1].closed);
  EXPECT_EQ(c.doors[2].door, 102);
  EXPECT_DOUBLE_EQ(c.doors[2].within, 2.5);
  EXPECT_FALSE(c.replan);
  EXPECT_DOUBLE_EQ(c.tolerances.at("planned_length_m").rel, 0.1);
  EXPECT_FALSE(c.tolerances.count("contacts"));               // ignored
  EXPECT_DOUBLE_EQ(c.tolerances.at("plan.samples").abs, 10);  // added
  EXPECT_TRUE(c.tolerances.count("time_to_goal_s"));          // the defaults stay
}

TEST(Suite, TimeBudgetReplacesIterations) {
  const Suite s = load_suite(test::write_temp(
      "time_suite.yaml",
      suite_with("  - {id: t, from: lab, to: office, time: 0.05}\n"
                 "  - {id: ti, from: lab, to: office, time: 0.05, iterations: 900}\n")));
  EXPECT_DOUBLE_EQ(s.cases[0].time_budget, 0.05);
  EXPECT_EQ(s.cases[0].iterations, 0);    // against the clock
  EXPECT_EQ(s.cases[1].iterations, 900);  // both given: the iterations bound it
}

TEST(Suite, RandomDoorsFromASeed) {
  const std::string path = test::write_temp(
      "random_doors_suite.yaml",
      suite_with("  - {id: rd, from: lab, to: office,"
                 " random_doors: {count: 3, rate: 0.1, seed: 4, reopen_after: 5}}\n"));
  const SuiteCase a = load_suite(path).cases.at(0), b = load_suite(path).cases.at(0);
  ASSERT_EQ(a.doors.size(), 6u);  // three closings, each reopened 5 s later
  EXPECT_TRUE(a.doors[0].closed);
  EXPECT_FALSE(a.doors[1].closed);
  EXPECT_DOUBLE_EQ(a.doors[1].time, a.doors[0].time + 5);
  EXPECT_LT(a.doors[0].time, a.doors[2].time);  // a Poisson process: increasing times
  EXPECT_NE(a.doors[0].door, a.doors[2].door);  // distinct doorways
  for (std::size_t k = 0; k < a.doors.size(); ++k) {
    EXPECT_EQ(a.doors[k].door, b.doors[k].door);
    EXPECT_DOUBLE_EQ(a.doors[k].time, b.doors[k].time);
  }
}

TEST(Suite, RefusesBadCountsRandomAndDoors) {
  auto message = [](const std::string& cases) {
    try {
      load_suite(test::write_temp("refused_suite.yaml", suite_with(cases)));
    } catch (const sgraph::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("  - {id: a, from: lab, to: office, iterations: 2.5}\n")
                .find("refused_suite.yaml:3: case 'a': `iterations` must be an integer"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, from: lab, to: office, seed: -1}\n").find("`seed` must be an"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, random: {seed: 3}}\n").find("`random` has no `count`"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, from: lab, to: office, random: {count: 2}}\n")
                .find("both `random` and `from`/`to`"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, random: {count: 2, clearance: 3}}\n").find("lower `clearance`"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, from: lab, to: office, doors: [{id: 104}]}\n")
                .find("neither close_at nor open_at"),
            std::string::npos);
  EXPECT_NE(
      message("  - {id: a, from: lab, to: office, modes: [fast]}\n").find("unknown mode 'fast'"),
      std::string::npos);
  EXPECT_NE(message("  - {id: a, from: lab, to: office, random_doors: {count: 2}}\n")
                .find("needs `count` and `rate`"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a b, from: lab, to: office}\n").find("white space"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, from: lab, to: office, tolerances: {contacts: {abs: -1}}}\n")
                .find("negative"),
            std::string::npos);
  // Found by fuzzing or by the bad-input table: each was accepted or escaped as a yaml-cpp
  // exception before.
  EXPECT_NE(message("  - {id: a, from: lab, to: office, bounds: {contacts: 0}}\n")
                .find("bound 'contacts' must be a map"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, from: lab, to: office, bounds: {contacts: {min: 2, max: 1}}}\n")
                .find("min 2 above max 1"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, from: lab, to: office, tolerances: {contacts: 5}}\n")
                .find("must be a map or `ignore`"),
            std::string::npos);
  EXPECT_NE(message("  - {id: a, from: lab, to: office, time: 0}\n").find("`time` must be in"),
            std::string::npos);
}

TEST(Suite, ParsesTextInMemoryLikeAFile) {
  const std::string path = test::source_dir() + "/scenes/suites/smoke.yaml";
  const Suite a = load_suite(path), b = parse_suite(test::read_file(path), path);
  ASSERT_EQ(a.cases.size(), b.cases.size());
  for (std::size_t k = 0; k < a.cases.size(); ++k) {
    EXPECT_EQ(a.cases[k].id, b.cases[k].id);
    EXPECT_EQ(a.cases[k].scene, b.cases[k].scene);
  }
}

TEST(SuiteCheck, BaselineToleranceDecides) {
  SuiteCase c;
  c.tolerances = {{"planned_length_m", {0.0, 0.02}}};
  const std::map<std::string, std::string> base = {{"status", "Success"},
                                                   {"planned_length_m", "10"}};
  nlohmann::json r = {{"status", "Success"}, {"planned_length_m", 10.19}};
  EXPECT_TRUE(check_case(c, r, &base).pass);
  r["planned_length_m"] = 10.21;
  const CaseVerdict v = check_case(c, r, &base);
  EXPECT_FALSE(v.pass);
  EXPECT_EQ(v.message, "metric planned_length_m = 10.21, baseline 10 (tolerance abs 0 + rel 0.02)");
  EXPECT_TRUE(check_case(c, r).pass);  // without a baseline only status and bounds count
}

}  // namespace
}  // namespace snav::eval
