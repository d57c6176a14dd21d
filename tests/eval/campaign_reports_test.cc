// JUnit, HTML report and progress line of a regression campaign, and the benchmark's OMPL
// log.
#include <gtest/gtest.h>

#include <limits>
#include <regex>

#include "snav/eval/bench_report.h"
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

TEST(OmplBenchmarkLog, OmplsFormatWithTheMachineAndProgress) {
  BenchSettings s;
  s.queries = 2;
  s.seed = 7;
  s.modes = {planner::Mode::Sps};
  s.planner.iterations = 300;
  BenchRow ok;
  ok.query = 0;
  ok.status = planner::PlanStatus::Success;
  ok.samples = 120;
  ok.raw_length = 10.5;
  ok.length = 10.25;
  ok.seconds = 0.0125;
  ok.optimum = 10.0;
  ok.progress = {{0.001, std::numeric_limits<double>::infinity(), 64}, {0.0025, 10.5, 128}};
  BenchRow no_route;
  no_route.query = 1;
  no_route.status = planner::PlanStatus::NoRoute;
  no_route.seconds = 0.0005;
  const BenchMachine machine{"bench-host", "2024-05-01 14:03:59", "Some CPU @ 3.0GHz", 16, 64000};
  EXPECT_EQ(ompl_benchmark_log({ok, no_route}, s, "paper", machine, 1.5),
            "OMPL version 1.5.2\n"
            "Experiment paper\n"
            "0 experiment properties\n"
            "Running on bench-host\n"
            "Starting at 2024-05-01 14:03:59\n"
            "<<<|\n"
            "S-Nav benchmark: 2 random queries, planner informedrrtstar, radius 0.2 m, 300 "
            "iterations per problem\n"
            "|>>>\n"
            "<<<|\n"
            "Model name: Some CPU @ 3.0GHz\n"
            "CPU(s): 16\n"
            "Memory: 64000 MB\n"
            "|>>>\n"
            "7 is the random seed\n"
            "0.1 seconds per run\n"
            "64000 MB per run\n"
            "2 runs per planner\n"
            "1.5 seconds spent to collect the data\n"
            "1 enum type\n"
            "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
            "Approximate solution|Exact solution|Crash|Unknown status\n"
            "1 planners\n"
            "geometric_sps\n"
            "2 common properties\n"
            "planner = informedrrtstar\n"
            "schedule = sequential\n"
            "8 properties for each run\n"
            "optimum REAL\nratio to optimum REAL\nraw length REAL\nsamples INTEGER\n"
            "solution length REAL\nsolved BOOLEAN\nstatus ENUM\ntime REAL\n"
            "2 runs\n"
            "10; 1.025; 10.5; 120; 10.25; 1; 6; 0.0125; \n"
            "; ; ; 0; ; 0; 8; 0.0005; \n"  // ABORT: OMPL 1.5 has no INFEASIBLE
            "3 progress properties for each run\n"
            "best cost REAL\niterations INTEGER\ntime REAL\n"
            "2 runs\n"
            "inf,64,0.001,;10.5,128,0.0025,;\n"
            "\n"
            ".\n");
}

TEST(OmplBenchmarkLog, ThisMachinesFacts) {
  const BenchMachine m = this_machine();
  EXPECT_FALSE(m.host.empty());
  EXPECT_TRUE(std::regex_match(m.start, std::regex(R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d)")))
      << m.start;
  EXPECT_FALSE(m.cpu_model.empty());
  EXPECT_GT(m.cpu_cores, 0u);
  EXPECT_GT(m.memory_mb, 0);
}

}  // namespace
}  // namespace snav::eval
