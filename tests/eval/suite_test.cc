#include "snav/eval/suite.h"

#include <gtest/gtest.h>

#include "eval/case_result_support.h"
#include "snav/eval/junit_report.h"
#include "snav/eval/suite_check.h"
#include "snav/map/global_map.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::eval {
namespace {

TEST(Suite, SmokeSuiteLoadsWithDefaultsAndPathsResolved) {
  const Suite s = load_suite(test::source_dir() + "/scenes/suites/smoke.yaml");
  EXPECT_EQ(s.name, "smoke");
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.cases[0].iterations, 1000);
  EXPECT_EQ(s.cases[1].iterations, 4000);  // a case overrides the defaults
  EXPECT_EQ(s.cases[1].mode, planner::Mode::SGraphs);
  EXPECT_EQ(s.cases[2].expect_status, sim::RunStatus::NoRoute);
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
  EXPECT_TRUE(check_case(c, test::result_of(r)).pass);
  r["cross_track_error_m"]["max"] = 0.2;
  const CaseVerdict v = check_case(c, test::result_of(r));
  EXPECT_FALSE(v.pass);
  EXPECT_EQ(v.message, "metric cross_track_error_m.max = 0.2 above max 0.1");
  r["status"] = "Collision";
  EXPECT_EQ(check_case(c, test::result_of(r)).message, "status Collision, expected Success");
  r = {{"status", "Success"}, {"contacts", 0}};
  EXPECT_EQ(check_case(c, test::result_of(r)).message,
            "metric cross_track_error_m.max is missing from the result");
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
  EXPECT_EQ(a.cases[4].mode, planner::Mode::Irrt);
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

// A given path is driven as it is: once per mode or per random pair it would only be
// driven again, under other names.
TEST(Suite, APathIsDrivenOnceNeverPerModeOrPair) {
  auto message = [](const std::string& text) {
    try {
      parse_suite(text, "p.yaml");
    } catch (const sgraph::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(suite_with("  - {id: a, path: p.csv, modes: [sps, irrt]}\n"))
                .find("p.yaml:3: case 'a': has both `path` and `modes`"),
            std::string::npos);
  EXPECT_NE(message(suite_with("  - {id: a, path: p.csv, random: {count: 2}}\n"))
                .find("has both `random` and `path`"),
            std::string::npos);
  // Modes in `defaults` are refused with a path too; the case's own `mode` keeps them off.
  const std::string modes_default = "defaults: {scene: s.yaml, modes: [sps, irrt]}\ncases:\n";
  EXPECT_NE(message(modes_default + "  - {id: a, path: p.csv}\n").find("both `path` and `modes`"),
            std::string::npos);
  const Suite one = parse_suite(modes_default + "  - {id: a, path: p.csv, mode: sps}\n", "p.yaml");
  ASSERT_EQ(one.cases.size(), 1u);
  EXPECT_EQ(one.cases[0].id, "a");
  // A case's own path keeps it from the defaults' `random`, as its own `from`/`to` do.
  const Suite mixed = parse_suite(
      "defaults: {scene: " + test::source_dir() +
          "/scenes/snav_paper.yaml,"
          " random: {count: 2, seed: 3}}\ncases:\n  - {id: r}\n  - {id: p, path: p.csv}\n",
      "p.yaml");
  ASSERT_EQ(mixed.cases.size(), 3u);
  EXPECT_EQ(mixed.cases[2].id, "p");
  EXPECT_EQ(mixed.cases[2].path, "p.csv");
}

// Random pairs beyond the limit are refused before a map is built or a pair drawn (two
// million once took 43 s and 3 GB before the refusal); the maps come from `map_of`.
TEST(Suite, RandomCasesAreCountedBeforeTheyAreDrawn) {
  int maps = 0;
  SuiteOptions options;
  options.max_cases = 10;
  options.map_of = [&maps](const std::string& scene) {
    ++maps;
    return std::make_shared<const map::GlobalMap>(
        map::GlobalMap::build(sgraph::load_scene(scene).scene));
  };
  try {
    parse_suite(suite_with("  - {id: a, random: {count: 6}, modes: [sps, irrt]}\n"), "p.yaml",
                options);
    FAIL() << "12 cases accepted with a limit of 10";
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("expands to more than 10 cases"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(maps, 0);
  const Suite s =
      parse_suite(suite_with("  - {id: a, random: {count: 5}}\n  - {id: b, random: {count: 5}}\n"),
                  "p.yaml", options);
  EXPECT_EQ(s.cases.size(), 10u);
  EXPECT_EQ(maps, 2);  // once per random case: what to cache is the caller's choice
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
  EXPECT_TRUE(check_case(c, test::result_of(r), &base).pass);
  r["planned_length_m"] = 10.21;
  const CaseVerdict v = check_case(c, test::result_of(r), &base);
  EXPECT_FALSE(v.pass);
  EXPECT_EQ(v.message, "metric planned_length_m = 10.21, baseline 10 (tolerance abs 0 + rel 0.02)");
  EXPECT_TRUE(
      check_case(c, test::result_of(r)).pass);  // without a baseline only status and bounds count
}

// The refusal of a suite, or "accepted".
std::string refusal(const std::string& text) {
  try {
    load_suite(test::write_temp("checked_suite.yaml", text));
  } catch (const sgraph::SceneError& e) {
    return e.what();
  }
  return "accepted";
}
bool holds(const std::string& msg, const std::string& fragment) {
  return msg.find(fragment) != std::string::npos;
}

TEST(SuiteRefuses, MisspeltKeysWithLineAndTheNearestKey) {
  const std::string m1 =
      refusal(suite_with("  - {id: a, from: lab, to: office, bonds: {contacts: {max: 0}}}\n"));
  EXPECT_TRUE(holds(
      m1, "checked_suite.yaml:3: case 'a': unknown key `bonds` (fix: did you mean `bounds`?)"))
      << m1;
  const std::string m2 =
      refusal(suite_with("  - id: a\n    from: lab\n    to: office\n    expct: NoRoute\n"));
  EXPECT_TRUE(holds(
      m2, "checked_suite.yaml:6: case 'a': unknown key `expct` (fix: did you mean `expect`?)"))
      << m2;
  const std::string m3 = refusal(suite_with("  - {id: a, from: lab, to: office, mdoe: irrt}\n"));
  EXPECT_TRUE(holds(m3, "unknown key `mdoe` (fix: did you mean `mode`?)")) << m3;
  // At the top level and in defaults.
  const std::string m4 = refusal("nmae: s\n" + suite_with("  - {id: a, from: lab, to: office}\n"));
  EXPECT_TRUE(
      holds(m4, "checked_suite.yaml:1: suite: unknown key `nmae` (fix: did you mean `name`?)"))
      << m4;
  const std::string m5 =
      refusal("defualts: {}\ncases:\n  - {id: a, scene: s.yaml, from: a, to: b}\n");
  EXPECT_TRUE(holds(m5, "unknown key `defualts` (fix: did you mean `defaults`?)")) << m5;
  const std::string m6 =
      refusal("defaults: {itertions: 10}\ncases:\n  - {id: a, scene: s.yaml, from: a, to: b}\n");
  EXPECT_TRUE(holds(m6, "checked_suite.yaml:1: defaults: unknown key `itertions`")) << m6;
  // Inside bounds, tolerances, door events, random and random_doors.
  EXPECT_TRUE(holds(
      refusal(
          suite_with("  - {id: a, from: lab, to: office, bounds: {contacts: {min: 0, mxa: 1}}}\n")),
      "case 'a' bound contacts: unknown key `mxa` (fix: did you mean `max`?)"));
  EXPECT_TRUE(holds(refusal(suite_with(
                        "  - {id: a, from: lab, to: office, tolerances: {contacts: {abss: 1}}}\n")),
                    "unknown key `abss` (fix: did you mean `abs`?)"));
  EXPECT_TRUE(holds(
      refusal(suite_with(
          "  - {id: a, from: lab, to: office, doors: [{id: 104, close_at: 1, open_att: 5}]}\n")),
      "case 'a' door 104: unknown key `open_att` (fix: did you mean `open_at`?)"));
  EXPECT_TRUE(holds(refusal(suite_with("  - {id: a, random: {count: 2, clearence: 0.3}}\n")),
                    "unknown key `clearence` (fix: did you mean `clearance`?)"));
  EXPECT_TRUE(holds(
      refusal(suite_with(
          "  - {id: a, from: lab, to: office, random_doors: {count: 1, rate: 0.1, reopen: 3}}\n")),
      "unknown key `reopen`"));
  // A key far from every other lists the keys.
  EXPECT_TRUE(holds(refusal(suite_with("  - {id: a, from: lab, to: office, colour: red}\n")),
                    "unknown key `colour` (fix: the keys here are id, scene, robot"));
}

TEST(SuiteRefuses, CaseIdsThatAreNotSafeFileNames) {
  const std::string fix = "case ids name files and folders: use letters, digits, '.', '_' and '-'";
  const std::string m =
      refusal(suite_with("  - {id: \"x';touch${IFS}PWNED;'\", from: lab, to: office}\n"));
  EXPECT_TRUE(holds(m,
                    "checked_suite.yaml:3: case #1: the id 'x';touch${IFS}PWNED;'' holds `'`, "
                    "unsafe in a file name"))
      << m;
  EXPECT_TRUE(holds(m, fix)) << m;
  for (const std::string bad :
       {"a/b", "..", ".hidden", "-rf", "a$b", "caf\xc3\xa9", "a\\\\b", "a b"})
    EXPECT_TRUE(
        holds(refusal(suite_with("  - {id: \"" + bad + "\", from: lab, to: office}\n")), fix))
        << bad;
  EXPECT_TRUE(
      holds(refusal(suite_with("  - {id: " + std::string(101, 'a') + ", from: lab, to: office}\n")),
            "is 101 characters long, more than 100"));
  const Suite s = load_suite(test::write_temp(
      "safe_ids.yaml",
      suite_with("  - {id: " + std::string(100, 'a') +
                 ", from: lab, to: office}\n"
                 "  - {id: A.b_c-9, from: lab, to: office, modes: [irrt, sps]}\n")));
  ASSERT_EQ(s.cases.size(), 3u);
  EXPECT_EQ(s.cases[1].id, "A.b_c-9/irrt");  // expansions keep their '/'
}

TEST(SuiteRefuses, ControlCharactersAndBadUtf8InNamesAndIds) {
  const std::string m1 =
      refusal("name: \"nightly\\e[2J\"\n" + suite_with("  - {id: a, from: lab, to: office}\n"));
  EXPECT_TRUE(holds(
      m1, "checked_suite.yaml:1: suite: `name` holds a control character (U+001B at offset 7)"))
      << m1;
  EXPECT_EQ(m1.find('\x1b'), std::string::npos);
  const std::string m2 = refusal(suite_with("  - {id: \"a\\x07\", from: lab, to: office}\n"));
  EXPECT_TRUE(holds(m2, "checked_suite.yaml:3: case #1: `id` holds a control character (U+0007"))
      << m2;
  const std::string m3 =
      refusal("name: caf\xe9\n" + suite_with("  - {id: a, from: lab, to: office}\n"));
  EXPECT_TRUE(holds(m3, "checked_suite.yaml:1: suite: `name` is not valid UTF-8 (byte 0xe9")) << m3;
  // Other text fields are echoed in messages: the same check.
  const std::string m4 = refusal(suite_with("  - {id: a, from: \"lab\\e[31m\", to: office}\n"));
  EXPECT_TRUE(holds(m4, "case 'a': `from` holds a control character")) << m4;
  // A printable UTF-8 suite name is fine.
  EXPECT_EQ(load_suite(test::write_temp("utf8.yaml",
                                        "name: caf\xc3\xa9\n" +
                                            suite_with("  - {id: a, from: lab, to: office}\n")))
                .name,
            "caf\xc3\xa9");
}

TEST(SuiteRefuses, DuplicateKeysWithTheirLines) {
  const std::string m = refusal(
      suite_with("  - id: a\n    from: lab\n    to: office\n    mode: sps\n    mode: irrt\n"));
  EXPECT_TRUE(holds(m, "checked_suite.yaml:7: duplicate key `mode` (also at line 6)")) << m;
  EXPECT_TRUE(holds(
      refusal(
          suite_with("  - {id: a, from: lab, to: office, bounds: {contacts: {max: 0, max: 5}}}\n")),
      "duplicate key `max`"));
}

TEST(Suite, EveryCaseFieldMaySitInDefaults) {
  const std::string scene = test::source_dir() + "/scenes/snav_paper.yaml";
  const Suite s = load_suite(test::write_temp(
      "defaults_suite.yaml",
      "defaults:\n  scene: " + scene +
          "\n  robot: r.urdf\n  bounds: {contacts: {max: 0}, min_clearance_m: {min: 0.1}}\n"
          "  block: [109]\n  doors: [{id: 106, close_at: 3}]\n  modes: [irrt, sps]\n"
          "cases:\n  - {id: a, from: lab, to: office}\n"
          "  - {id: b, from: lab, to: office, mode: sgraphs, block: [], bounds: {contacts: {max: "
          "2}}}\n"));
  ASSERT_EQ(s.cases.size(), 3u);
  EXPECT_EQ(s.cases[0].id, "a/irrt");
  EXPECT_EQ(s.cases[0].block, std::vector<long>{109});
  ASSERT_EQ(s.cases[0].doors.size(), 1u);
  EXPECT_EQ(s.cases[0].doors[0].door, 106);
  EXPECT_EQ(*s.cases[0].bounds.at("contacts").max, 0.0);
  const SuiteCase& b = s.cases[2];
  EXPECT_EQ(b.id, "b");  // its own `mode` over the defaults' `modes`
  EXPECT_EQ(b.mode, planner::Mode::SGraphs);
  EXPECT_TRUE(b.block.empty());
  EXPECT_EQ(*b.bounds.at("contacts").max, 2.0);         // its own bound replaces the default one
  EXPECT_EQ(*b.bounds.at("min_clearance_m").min, 0.1);  // and the others stay
  EXPECT_TRUE(
      holds(refusal("defaults: {id: x}\ncases:\n  - {id: a, scene: s.yaml, from: a, to: b}\n"),
            "checked_suite.yaml:1: defaults: `id` cannot be a default"));
}

TEST(JunitReport, NamesAndMessagesAreEscapedToValidXml) {
  const nlohmann::json r = {{"case", "a'b\"c"},
                            {"pass", false},
                            {"failure", std::string("metric <x> & \x1b[31m\x00", 19)},
                            {"message", "tab\there \xff"}};
  const std::string x = junit_xml("suite<'&'>", {test::result_of(r)}, {"lost\x07"});
  EXPECT_NE(x.find("<testsuite name=\"suite&lt;&apos;&amp;&apos;&gt;\""), std::string::npos) << x;
  EXPECT_NE(x.find("name=\"a&apos;b&quot;c\""), std::string::npos) << x;
  EXPECT_NE(x.find("failure message=\"metric &lt;x&gt; &amp; \xef\xbf\xbd[31m\xef\xbf\xbd\""),
            std::string::npos)
      << x;
  EXPECT_NE(x.find(">tab&#9;here \xef\xbf\xbd</failure>"), std::string::npos) << x;
  EXPECT_NE(x.find("name=\"lost\xef\xbf\xbd\""), std::string::npos) << x;
  for (const char c : x) {
    const auto u = static_cast<unsigned char>(c);
    EXPECT_TRUE(u >= 0x20 || c == '\n') << "a raw control character in the XML: " << int(u);
  }
}

}  // namespace
}  // namespace snav::eval
