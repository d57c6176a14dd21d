// Stress campaigns of blocked-door replanning (`snav stress`): random queries on a scene,
// each with doors that close as the robot comes near (or at random times), run, judged and
// summed up; sharded, resumed and merged like a regression campaign.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "snav/eval/suite.h"
#include "snav/harness/campaign_report.h"
#include "snav/harness/slurm_campaign.h"
#include "snav/map/global_map.h"
#include "snav/nav/replanning_navigator.h"

namespace snav::harness {

/// Every setting of a stress campaign.
struct StressSpec {
  std::string scene, out = "out/stress", robot;
  std::string mode = "sps", shard;
  int runs = 100, closures = 1, jobs = 0, worst = 3;
  long iterations = 1500;
  std::uint32_t seed = 1;
  double near_min = 1.5, near_max = 3.0, max_time = 180;
  double rate = 0, reopen_after = 0;  // closures at random times (per simulated second)
  double replan_effort = nav::NavigatorSettings{}.replan_effort;
  bool resume = false;
  std::string merge_dir;  // join the shard folders DIR/<i> instead of running (the finish job)
  /// Throws std::invalid_argument naming the option and its range.
  void validate() const;
};

/// The campaign as a suite: run k is a random pair (from the seed) whose first `closures`
/// doorways on its route, then others at random, close when the robot comes within a random
/// distance of them. Every shard and every resume makes the same cases.
eval::Suite stress_suite(const StressSpec& spec, const map::GlobalMap& map);

/// What a finished campaign printed and wrote.
struct StressReport {
  std::vector<std::pair<std::string, std::string>> rows;  // the summary, as read by people
  CampaignTally tally;
  nlohmann::json summary;  // the summary as numbers: eval::StressSummary::to_json()
};

class CaseRunner;

class StressCampaign {
 public:
  /// Validates the settings, loads the scene and checks every case before anything runs.
  explicit StressCampaign(StressSpec spec);
  ~StressCampaign();

  /// `--slurm`: the same arguments travel to every shard; the merge renders the worst runs.
  /// Returns when submitted.
  int submit(const SlurmOptions& options);

  /// Runs the shard's cases (or joins the shard folders of `merge_dir`), renders the worst
  /// runs, writes summary.json and the campaign's files.
  StressReport run();

 private:
  StressSpec spec_;
  eval::Suite suite_;
  std::vector<const eval::SuiteCase*> mine_;
  nav::NavigatorSettings nav_;
  std::unique_ptr<CaseRunner> runner_;
};

}  // namespace snav::harness
