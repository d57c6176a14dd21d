// S-Nav in the loop (paper §3.3): the robot watches the doorways ahead on its route with its
// lidar; a doorway seen closed is cut from the semantic graph and the plan is mended from
// the robot's pose, re-solving only the subproblems the cut changed. With no route left the
// robot stops and the run ends NoRoute.
#pragma once

#include <optional>
#include <set>
#include <vector>

#include "snav/map/global_map.h"
#include "snav/nav/door_detector.h"
#include "snav/sim/navigator.h"
#include "snav/planner/snav_planner.h"

namespace snav::nav {

struct Detection {
  double time = 0;
  sgraph::Id doorway = 0;
  double distance = 0;  // m from the sensor to the doorway's near mouth
  int considered = 0, hits = 0;
};

struct Replan {
  double time = 0;
  sgraph::Id doorway = 0;  // the one just cut
  double wall_seconds = 0;
  int solved = 0, reused = 0;  // subproblems solved again against carried over
  planner::PlanStatus status = planner::PlanStatus::PlanFailed;
  double length = 0;
  std::optional<double> scratch_seconds;  // a fresh planner's time for the same query
  std::optional<double> scratch_length;   // and its path's length (Success only)
};

struct NavigatorSettings {
  DetectorSettings detector;
  bool measure_scratch = false;  // also time a from-scratch plan at each replan (benchmarks)
  /// A replan's share of the planner's budget (time or iterations) for the subproblems it
  /// solves again; the rest of the route is reused and the final optimisation restores the
  /// quality (BENCHMARKS.md measures both against a from-scratch plan).
  double replan_effort = 0.1;

  /// Throws std::invalid_argument naming the setting.
  void validate() const;
};

class ReplanningNavigator : public sim::Navigator {
 public:
  /// `planner` made `initial` (its reusable subproblems live there) and plans every mend;
  /// it must outlive the navigator.
  ReplanningNavigator(const map::GlobalMap& map, planner::SnavPlanner& planner,
                      const planner::Plan& initial, const NavigatorSettings& settings);

  /// Only while a doorway ahead is within the detector's range (plus a margin for the
  /// sensor's offset from the axle): elsewhere a scan has nothing to look at.
  bool wants_scan(const sim::Pose2& pose) override;
  sim::NavDecision on_scan(const sim::LidarScan& scan, const sim::Pose2& pose) override;
  /// Plans again from the pose, with every doorway cut so far still cut: a stuck robot may
  /// have drifted where the old path no longer leads cleanly.
  sim::NavDecision on_stuck(const sim::Pose2& pose, double time) override;

  const std::vector<Detection>& detections() const { return detections_; }
  const std::vector<Replan>& replans() const { return replans_; }
  const planner::Plan& plan() const { return plan_; }

  /// The doorways still ahead on the route for a robot in room index `at` of it.
  std::vector<sgraph::Id> doorways_ahead() const;

 private:
  void track(const sim::Pose2& pose);
  sim::NavDecision mend(const sim::LidarScan& scan, const sim::Pose2& pose, sgraph::Id cut);
  /// The plan becomes `next`, tracked from `here`.
  sim::NavDecision adopt(const planner::Plan& next, const map::Point& here);
  /// A start for the planner at the robot's position: the point itself, or the nearest one
  /// with the planner's clearance within 0.3 m.
  map::Point plannable(const map::Point& p) const;

  const map::GlobalMap& map_;
  planner::SnavPlanner& planner_;
  planner::Plan plan_;
  NavigatorSettings s_;
  std::size_t room_index_ = 0;  // where the robot is along plan_.route.rooms
  sgraph::Id last_room_ = 0;
  std::map<sgraph::Id, int> closed_streak_;
  std::vector<Detection> detections_;
  std::vector<Replan> replans_;
};

}  // namespace snav::nav
