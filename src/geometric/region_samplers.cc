#include "geometric/region_samplers.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <limits>

#include "geometric/opening_goal.h"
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
  start_ = to_point(pdef->getStartState(0));
  if (const auto* opening = dynamic_cast<const OpeningGoal*>(pdef->getGoal().get())) {
    g1_ = opening->a();
    g2_ = opening->b();
  } else {
    g1_ = g2_ = to_point(pdef->getGoal()->as<ompl::base::GoalState>()->getState());
  }
  mid_ = map::Point(0.5 * (g1_.x() + g2_.x()), 0.5 * (g1_.y() + g2_.y()));
  half_ = 0.5 * std::hypot(g2_.x() - g1_.x(), g2_.y() - g1_.y());
  const map::Point q = map::closest_on_segment(start_, g1_, g2_);
  c_min_ = std::hypot(q.x() - start_.x(), q.y() - start_.y());
}

double RegionInformedSampler::heuristic(const map::Point& p) const {
  const map::Point q = map::closest_on_segment(p, g1_, g2_);
  return std::hypot(p.x() - start_.x(), p.y() - start_.y()) +
         std::hypot(p.x() - q.x(), p.y() - q.y());
}

RegionInformedSampler::Ellipse RegionInformedSampler::bounding_ellipse(double c) const {
  // |p - start| + d(p, goal) < c implies |p - start| + |p - mid| < c + half: an ellipse with
  // foci start and the goal's middle (exactly the informed ellipse for a point goal).
  Ellipse e;
  const double fd = std::hypot(mid_.x() - start_.x(), mid_.y() - start_.y());
  e.a = 0.5 * (c + half_);
  e.b = std::sqrt(std::max(0.0, e.a * e.a - 0.25 * fd * fd));
  e.cx = 0.5 * (start_.x() + mid_.x());
  e.cy = 0.5 * (start_.y() + mid_.y());
  e.ux = fd > 0 ? (mid_.x() - start_.x()) / fd : 1.0;
  e.uy = fd > 0 ? (mid_.y() - start_.y()) / fd : 0.0;
  return e;
}

bool RegionInformedSampler::sample_within(map::Point& p, double c) {
  if (!std::isfinite(c)) {
    p = region_.sample(rng_);
    return true;
  }
  if (c <= c_min_ * (1.0 + 1e-9)) return false;  // the straight line: nothing left to sample
  const Ellipse e = bounding_ellipse(c);
  const double ellipse = M_PI * e.a * e.b;
  // Rejection from whichever set is smaller: the ellipse or the region.
  for (unsigned k = 0; k < numIters_; ++k) {
    if (ellipse < region_.area()) {
      const double r = std::sqrt(rng_.uniform01()), t = rng_.uniformReal(0, 2 * M_PI);
      const double ex = e.a * r * std::cos(t), ey = e.b * r * std::sin(t);
      p = map::Point(e.cx + e.ux * ex - e.uy * ey, e.cy + e.uy * ex + e.ux * ey);
      if (region_.contains(p) && (half_ == 0 || heuristic(p) < c)) return true;
    } else {
      p = region_.sample(rng_);
      if (heuristic(p) < c) return true;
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
    if (heuristic(p) >= min_cost.value()) {
      set_point(state, p);
      ++counter_->samples;
      return true;
    }
  }
  return false;
}

double RegionInformedSampler::getInformedMeasure(const ompl::base::Cost& current) const {
  const double c = current.value();
  if (!std::isfinite(c)) return region_.area();
  if (c <= c_min_) return 0.0;
  const Ellipse e = bounding_ellipse(c);
  return std::min(M_PI * e.a * e.b, region_.area());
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
