#include "geometric/region_samplers.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <limits>

#include "geometric/validity_checkers.h"

namespace snav::geometric {

namespace {
void set_point(ompl::base::State* s, const map::Point& p) {
  auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
  v->values[0] = p.x();
  v->values[1] = p.y();
}
}  // namespace

RegionStateSampler::RegionStateSampler(const ompl::base::StateSpace* space,
                                       const PlanningRegion& region,
                                       std::shared_ptr<SampleCounter> counter, std::uint32_t seed)
    : ompl::base::StateSampler(space), region_(region), counter_(std::move(counter)) {
  rng_.setLocalSeed(seed);
}

void RegionStateSampler::sampleUniform(ompl::base::State* state) {
  set_point(state, region_.sample(rng_));
  ++counter_->samples;
}

void RegionStateSampler::sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                                           double d) {
  const map::Point c = to_point(near);
  for (int k = 0; k < 100; ++k) {
    // y first, in sequence: the same draws from a seed whatever the compiler (see
    // PlanningRegion::sample).
    const double dy = rng_.uniformReal(-d, d);
    const double dx = rng_.uniformReal(-d, d);
    const map::Point p(c.x() + dx, c.y() + dy);
    if (region_.contains(p)) {
      set_point(state, p);
      ++counter_->samples;
      return;
    }
  }
  sampleUniform(state);
}

void RegionStateSampler::sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                                        double sd) {
  const map::Point c = to_point(mean);
  for (int k = 0; k < 100; ++k) {
    const double y = rng_.gaussian(c.y(), sd);  // y first, in sequence (as above)
    const double x = rng_.gaussian(c.x(), sd);
    const map::Point p(x, y);
    if (region_.contains(p)) {
      set_point(state, p);
      ++counter_->samples;
      return;
    }
  }
  sampleUniform(state);
}

RegionInformedSampler::RegionInformedSampler(const ompl::base::ProblemDefinitionPtr& pdef,
                                             unsigned int max_calls, const PlanningRegion& region,
                                             std::shared_ptr<SampleCounter> counter,
                                             std::uint32_t seed)
    : ompl::base::InformedSampler(pdef, max_calls), region_(region), counter_(std::move(counter)) {
  rng_.setLocalSeed(seed);
  f1_ = to_point(pdef->getStartState(0));
  const auto goal = pdef->getGoal()->as<ompl::base::GoalState>();
  f2_ = to_point(goal->getState());
}

bool RegionInformedSampler::sample_within(map::Point& p, double c) {
  const double fd = std::hypot(f2_.x() - f1_.x(), f2_.y() - f1_.y());
  if (!std::isfinite(c)) {
    p = region_.sample(rng_);
    return true;
  }
  if (c <= fd * (1.0 + 1e-9)) return false;  // the straight line: nothing left to sample
  const double a = 0.5 * c, b = std::sqrt(a * a - 0.25 * fd * fd);
  const double ellipse = M_PI * a * b;
  const double cx = 0.5 * (f1_.x() + f2_.x()), cy = 0.5 * (f1_.y() + f2_.y());
  const double ux = fd > 0 ? (f2_.x() - f1_.x()) / fd : 1.0,
               uy = fd > 0 ? (f2_.y() - f1_.y()) / fd : 0.0;
  // Rejection from whichever set is smaller: the ellipse or the region.
  for (unsigned k = 0; k < numIters_; ++k) {
    if (ellipse < region_.area()) {
      const double r = std::sqrt(rng_.uniform01()), t = rng_.uniformReal(0, 2 * M_PI);
      const double ex = a * r * std::cos(t), ey = b * r * std::sin(t);
      p = map::Point(cx + ux * ex - uy * ey, cy + uy * ex + ux * ey);
      if (region_.contains(p)) return true;
    } else {
      p = region_.sample(rng_);
      if (std::hypot(p.x() - f1_.x(), p.y() - f1_.y()) +
              std::hypot(p.x() - f2_.x(), p.y() - f2_.y()) <
          c)
        return true;
    }
  }
  return false;
}

bool RegionInformedSampler::sampleUniform(ompl::base::State* state,
                                          const ompl::base::Cost& max_cost) {
  map::Point p;
  if (!sample_within(p, max_cost.value())) return false;
  set_point(state, p);
  ++counter_->samples;
  return true;
}

bool RegionInformedSampler::sampleUniform(ompl::base::State* state,
                                          const ompl::base::Cost& min_cost,
                                          const ompl::base::Cost& max_cost) {
  for (unsigned k = 0; k < numIters_; ++k) {
    map::Point p;
    if (!sample_within(p, max_cost.value())) return false;
    const double h =
        std::hypot(p.x() - f1_.x(), p.y() - f1_.y()) + std::hypot(p.x() - f2_.x(), p.y() - f2_.y());
    if (h >= min_cost.value()) {
      set_point(state, p);
      ++counter_->samples;
      return true;
    }
  }
  return false;
}

double RegionInformedSampler::getInformedMeasure(const ompl::base::Cost& current) const {
  const double c = current.value();
  const double fd = std::hypot(f2_.x() - f1_.x(), f2_.y() - f1_.y());
  if (!std::isfinite(c)) return region_.area();
  if (c <= fd) return 0.0;
  const double a = 0.5 * c, b = std::sqrt(a * a - 0.25 * fd * fd);
  return std::min(M_PI * a * b, region_.area());
}

RegionPathLengthObjective::RegionPathLengthObjective(const ompl::base::SpaceInformationPtr& si,
                                                     const PlanningRegion& region,
                                                     std::shared_ptr<SampleCounter> counter,
                                                     std::uint32_t seed)
    : ompl::base::PathLengthOptimizationObjective(si),
      region_(region),
      counter_(std::move(counter)),
      seed_(seed) {}

ompl::base::InformedSamplerPtr RegionPathLengthObjective::allocInformedStateSampler(
    const ompl::base::ProblemDefinitionPtr& pdef, unsigned int max_calls) const {
  return std::make_shared<RegionInformedSampler>(pdef, max_calls, region_, counter_, seed_ + 7919u);
}

}  // namespace snav::geometric
