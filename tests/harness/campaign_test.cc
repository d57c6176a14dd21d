// The campaign logic without the binary: shards, judging, resume, the shard reader behind
// merge, and what a finished campaign writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "snav/eval/result_store.h"
#include "snav/eval/suite.h"
#include "snav/harness/campaign_merge.h"
#include "snav/harness/campaign_report.h"
#include "snav/harness/campaign_runner.h"
#include "snav/harness/case_runner.h"
#include "snav/harness/slurm_campaign.h"
#include "snav/sgraph/scene_error.h"
#include "test_support.h"

namespace snav::harness {
namespace {

namespace fs = std::filesystem;

/// A suite of two-room cases from west to east (`n` of them, ids c0, c1, ...).
eval::Suite suite_of(int n, const std::string& extra = "") {
  std::string text = "name: t\ndefaults: {scene: " + test::source_dir() +
                     "/tests/cli/bad_input/two_rooms.yaml, robot: " + test::source_dir() +
                     "/models/diffbot.urdf, iterations: 300, max_time: 60" + extra + "}\ncases:\n";
  for (int k = 0; k < n; ++k)
    text += "  - {id: c" + std::to_string(k) + ", from: west, to: east, seed: " +
            std::to_string(k + 1) + "}\n";
  return eval::parse_suite(text, (test::temp_dir() / "t.yaml").string());
}

std::vector<const eval::SuiteCase*> all(const eval::Suite& s) {
  std::vector<const eval::SuiteCase*> out;
  for (const eval::SuiteCase& c : s.cases) out.push_back(&c);
  return out;
}

eval::CaseResult result(const std::string& id, const std::string& fingerprint,
                        sim::RunStatus status = sim::RunStatus::Success, double length = 4.2) {
  eval::CaseResult r;
  r.case_id = id;
  r.fingerprint = fingerprint;
  r.status = status;
  r.mode = "sps";
  r.pass = true;
  r.figures = {{"planned_length_m", length}};
  return r;
}

/// A fresh folder under the test's temporary folder.
std::string folder(const std::string& name) {
  const fs::path p = test::temp_dir() / "campaign" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

void write_results(const std::string& dir, const std::vector<eval::CaseResult>& rs) {
  eval::ResultAppender w(dir + "/results.jsonl");
  for (const eval::CaseResult& r : rs) w.append(r);
}

TEST(Shards, EveryCaseInExactlyOneSliceAndBadSlicesRefused) {
  const eval::Suite s = suite_of(5);
  std::vector<int> seen(5, 0);
  for (int i = 0; i < 3; ++i)
    for (const eval::SuiteCase* c : shard_cases(s, std::to_string(i) + "/3"))
      ++seen[static_cast<std::size_t>(c - s.cases.data())];
  for (int n : seen) EXPECT_EQ(n, 1);
  EXPECT_EQ(shard_cases(s, "").size(), 5u);
  for (const char* bad : {"3/3", "-1/2", "1/0", "x", "1/2/3"})
    EXPECT_THROW(shard_cases(s, bad), std::invalid_argument) << bad;
}

TEST(Judging, StatusBoundsAndABaselineThatIsShownWhileRewritten) {
  eval::Suite s = suite_of(1);
  eval::SuiteCase& c = s.cases[0];
  c.tolerances = {{"planned_length_m", {0.0, 0.01}}};
  const eval::Baseline base = {{"c0", {{"status", "Success"}, {"planned_length_m", "4"}}}};
  eval::CaseResult r = result("c0", "f", sim::RunStatus::Success, 4.2);  // 5% longer
  record_verdict(regress_judge(base, false), c, r);
  EXPECT_FALSE(r.pass);
  EXPECT_NE(r.failure.find("planned_length_m = 4.2, baseline 4"), std::string::npos) << r.failure;
  ASSERT_TRUE(r.baseline);
  record_verdict(regress_judge(base, true), c, r);  // rewriting: shown, not enforced
  EXPECT_TRUE(r.pass) << r.failure;
  EXPECT_TRUE(r.baseline);
  r.status = sim::RunStatus::Collision;
  record_verdict(regress_judge({}, false), c, r);
  EXPECT_EQ(r.failure, "status Collision, expected Success");
  EXPECT_FALSE(r.baseline);  // no entry: nothing compared
}

TEST(Resume, KeepsMatchingResultsJudgesThemAgainAndRefusesAnotherSuitesFolder) {
  const eval::Suite s = suite_of(2);
  const std::string dir = folder("resume");
  CampaignRun run{dir, 1, true, RenderPolicy::None, {{"c0", "f0"}, {"c1", "f1"}}};
  // Both results there and made from these inputs: nothing runs (the runner has no scenes).
  eval::CaseResult stale_verdict = result("c1", "f1");
  stale_verdict.pass = false;
  stale_verdict.failure = "an old verdict";
  write_results(dir, {result("c0", "f0"), stale_verdict});
  CaseRunner runner;
  const auto done = run_campaign(all(s), runner, run, regress_judge({}, false));
  ASSERT_EQ(done.size(), 2u);
  EXPECT_TRUE(done.at("c1").pass) << "a kept result is judged again";

  // A result of a case this campaign does not have: another suite's folder.
  write_results(dir, {result("other", "f9")});
  EXPECT_THROW(run_campaign(all(s), runner, run, regress_judge({}, false)),
               std::invalid_argument);
  // None made from these inputs: refused before the folder changes.
  fs::remove(dir + "/results.jsonl");
  write_results(dir, {result("c0", "old"), result("c1", "old")});
  const std::string before = test::read_file(dir + "/results.jsonl");
  EXPECT_THROW(run_campaign(all(s), runner, run, regress_judge({}, false)),
               std::invalid_argument);
  EXPECT_EQ(test::read_file(dir + "/results.jsonl"), before);
}

TEST(Resume, RunsWhatIsMissingOrStaleAndAppendsIt) {
  const eval::Suite s = suite_of(2);
  const std::string dir = folder("resume-run");
  CaseRunner runner;
  runner.prepare(s, all(s));
  CampaignRun run{dir, 2, true, RenderPolicy::None, {{"c0", "f0"}, {"c1", "f1"}}};
  write_results(dir, {result("c0", "f0", sim::RunStatus::Success, 99.0)});
  const auto done = run_campaign(all(s), runner, run, regress_judge({}, false));
  ASSERT_EQ(done.size(), 2u);
  EXPECT_EQ(done.at("c0").figures.at("planned_length_m"), 99.0);  // kept, not run again
  const eval::CaseResult& fresh = done.at("c1");
  EXPECT_EQ(fresh.status, sim::RunStatus::Success) << fresh.message;
  EXPECT_EQ(fresh.fingerprint, "f1");
  EXPECT_TRUE(fresh.pass) << fresh.failure;
  EXPECT_EQ(eval::read_results(dir + "/results.jsonl").size(), 2u);  // durable on disk
}

TEST(ShardReader, JoinsShardsAndRefusesOverlapsStrangersAndStaleResults) {
  const eval::Suite s = suite_of(3);
  const std::map<std::string, std::string> fp = {{"c0", "f0"}, {"c1", "f1"}, {"c2", "f2"}};
  const std::string a = folder("shard-a"), b = folder("shard-b");
  write_results(a, {result("c0", "f0"), result("c2", "f2")});
  write_results(b, {result("c1", "f1")});
  const ShardResults joined = read_shard_results(all(s), {a, b}, fp, "t");
  EXPECT_EQ(joined.results.size(), 3u);
  EXPECT_EQ(joined.source.at("c1"), b);

  const auto refusal = [&](const std::vector<std::string>& dirs) -> std::string {
    try {
      read_shard_results(all(s), dirs, fp, "t");
    } catch (const sgraph::SceneError& e) {
      return e.what();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(refusal({a, a}).find("the shards overlap"), std::string::npos);
  const std::string c = folder("shard-c");
  write_results(c, {result("elsewhere", "f")});
  EXPECT_NE(refusal({c}).find("is not in suite t"), std::string::npos);
  const std::string d = folder("shard-d");
  write_results(d, {result("c0", "stale")});
  EXPECT_NE(refusal({d}).find("was run from other inputs"), std::string::npos);
  EXPECT_NE(refusal({folder("empty")}).find("does not exist"), std::string::npos);
}

TEST(FinishCampaign, WritesResultsInSuiteOrderAndCountsMissingCases) {
  const eval::Suite s = suite_of(3);
  const std::string dir = folder("finish");
  eval::CaseResult failed = result("c2", "f2", sim::RunStatus::Stuck);
  failed.pass = false;
  const CampaignTally t =
      finish_campaign(s, all(s), {{"c2", failed}, {"c0", result("c0", "f0")}}, {dir, "", false, {}});
  EXPECT_EQ(t.passed, 1u);
  EXPECT_EQ(t.failed, 1u);
  EXPECT_EQ(t.missing, 1u);
  EXPECT_FALSE(t.clean());
  const std::string lines = test::read_file(dir + "/results.jsonl");
  EXPECT_LT(lines.find("\"c0\""), lines.find("\"c2\""));  // suite order, not finishing order
  EXPECT_NE(test::read_file(dir + "/junit.xml").find("name=\"c1\"><error"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/report/index.html"));
}

TEST(CaseResultDocument, RoundTripsAndRefusesAnotherSchema) {
  eval::CaseResult r = result("c0", "f0", sim::RunStatus::NoRoute);
  r.route_existed = false;
  r.perception = eval::Perception{true, 12, {{1.5, 106, 2.0, 30, 9, false, 0.4}}, 0,
                                  {{1.6, 106, 2, 3, "Success", 9.5, 9.25}}, {{1.1, 106, true}}};
  r.wall = eval::WallTimes{0.1, 2.0, 25.0, {0.01}, std::vector<double>{0.04}};
  r.media = {{"video", "media/c0/run.mp4"}};
  const nlohmann::json j = r.to_json();
  EXPECT_EQ(j.at("schema_version"), eval::kCaseResultSchema);
  EXPECT_EQ(eval::CaseResult::from_json(j).to_json(), j);
  nlohmann::json other = j;
  other["schema_version"] = eval::kCaseResultSchema + 1;
  EXPECT_THROW(eval::CaseResult::from_json(other), std::invalid_argument);
  other = j;
  other["status"] = "Teleported";
  EXPECT_THROW(eval::CaseResult::from_json(other), std::invalid_argument);
  other = j;
  other["perception"]["scans"] = "many";  // a field the shape check leaves untyped
  EXPECT_THROW(eval::CaseResult::from_json(other), std::invalid_argument);
  other = j;
  other["perception"]["door_log"] = {{{"doorway", "front"}}};
  EXPECT_THROW(eval::CaseResult::from_json(other), std::invalid_argument);
}

TEST(SlurmCampaignRecord, RoundTripsAndRefusesAPartialFile) {
  SlurmCampaign c;
  c.spec.kind = "regress";
  c.spec.name = "smoke";
  c.spec.out = "/abs/out";
  c.spec.task_args = {"regress", "/abs/suite.yaml"};
  c.spec.suite = "/abs/suite.yaml";
  c.shards = 3;
  c.retries = 2;
  c.snav = "/abs/snav";
  c.sbatch_args = {"--qos=x"};
  c.attempts = {{"41", "42", {0, 1, 2}, 1.5}, {"43", "44", {1}, 2.5}};
  c.merged_exit_status = 1;
  c.merged_attempts = 2;
  const nlohmann::json j = c.to_json();
  EXPECT_EQ(SlurmCampaign::from_json(j).to_json(), j);
  nlohmann::json partial = j;
  partial.erase("retries");
  EXPECT_THROW(SlurmCampaign::from_json(partial), std::invalid_argument);
  partial = j;
  partial["attempts"][0]["shards"] = "all";
  EXPECT_THROW(SlurmCampaign::from_json(partial), std::invalid_argument);
}

}  // namespace
}  // namespace snav::harness
