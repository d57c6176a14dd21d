#include "geometric/opening_goal.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>

#include "geometric/validity_checkers.h"

namespace snav::geometric {

OpeningGoal::OpeningGoal(const ompl::base::SpaceInformationPtr& si, const map::Point& a,
                         const map::Point& b, std::uint32_t seed, unsigned max_samples)
    : ompl::base::GoalSampleableRegion(si), a_(a), b_(b), max_samples_(max_samples) {
  rng_.setLocalSeed(seed);
  setThreshold(1e-9);  // goal states lie exactly on the segment
}

double OpeningGoal::distanceGoal(const ompl::base::State* st) const {
  const map::Point p = to_point(st), q = map::closest_on_segment(p, a_, b_);
  return std::hypot(p.x() - q.x(), p.y() - q.y());
}

void OpeningGoal::sampleGoal(ompl::base::State* st) const {
  const double t = rng_.uniform01();
  auto* s = st->as<ompl::base::RealVectorStateSpace::StateType>();
  s->values[0] = a_.x() + t * (b_.x() - a_.x());
  s->values[1] = a_.y() + t * (b_.y() - a_.y());
}

}  // namespace snav::geometric
