// A goal region along a doorway's opening: a subproblem may end anywhere the
// robot's centre can cross the doorway, not only at its centre, so the joined path is not
// forced through every doorway's middle.
#pragma once

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include "snav/map/geometry.h"

namespace snav::geometric {

/// The segment a-b (a point when a == b), sampled uniformly along its length.
class OpeningGoal : public ompl::base::GoalSampleableRegion {
 public:
  /// `max_samples`: how many goal states a planner may draw (see maxSampleCount).
  OpeningGoal(const ompl::base::SpaceInformationPtr& si, const map::Point& a, const map::Point& b,
              std::uint32_t seed, unsigned max_samples = 1u << 20);
  double distanceGoal(const ompl::base::State* st) const override;
  void sampleGoal(ompl::base::State* st) const override;
  /// Goal states are drawn afresh each time: RRT* keeps sampling them (each reaches the
  /// opening at another point). BIT* instead adds every one to its graph as it sets up, so it
  /// must be given few (with a million it never left its set-up).
  unsigned int maxSampleCount() const override { return max_samples_; }

  const map::Point& a() const { return a_; }
  const map::Point& b() const { return b_; }

 private:
  map::Point a_, b_;
  mutable ompl::RNG rng_;
  unsigned max_samples_;
};

}  // namespace snav::geometric
