// Samplers restricted to a PlanningRegion, counting every sample they create (the paper
// records samples per run).
//
// OMPL 1.5.2's PathLengthDirectInfSampler ignores custom state samplers, so informed
// planners get RegionInformedSampler through RegionPathLengthObjective's
// allocInformedStateSampler: informed sampling (the ellipse of Gammell et al.) intersected
// with the region.
#pragma once

#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>

#include <atomic>
#include <memory>

#include "snav/geometric/planning_region.h"

namespace snav::geometric {

/// Shared by the samplers of one planning run.
struct SampleCounter {
  std::atomic<long> samples{0};
};

/// Uniform samples in the region (for planners that use the space's sampler).
class RegionStateSampler : public ompl::base::StateSampler {
 public:
  RegionStateSampler(const ompl::base::StateSpace* space, const PlanningRegion& region,
                     std::shared_ptr<SampleCounter> counter, std::uint32_t seed);
  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                         double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                      double stdDev) override;

 private:
  const PlanningRegion& region_;
  std::shared_ptr<SampleCounter> counter_;
};

/// Samples in {x in region : |x - start| + d(x, goal) < c} (c: the current best cost; the goal
/// a point, or a doorway's opening: an OpeningGoal).
class RegionInformedSampler : public ompl::base::InformedSampler {
 public:
  RegionInformedSampler(const ompl::base::ProblemDefinitionPtr& pdef, unsigned int max_calls,
                        const PlanningRegion& region, std::shared_ptr<SampleCounter> counter,
                        std::uint32_t seed);
  bool sampleUniform(ompl::base::State* state, const ompl::base::Cost& max_cost) override;
  bool sampleUniform(ompl::base::State* state, const ompl::base::Cost& min_cost,
                     const ompl::base::Cost& max_cost) override;
  bool hasInformedMeasure() const override { return true; }
  double getInformedMeasure(const ompl::base::Cost& current_cost) const override;

 private:
  struct Ellipse {
    double a, b, cx, cy, ux, uy;  // semi-axes, centre, major axis direction
  };
  bool sample_within(map::Point& p, double max_cost);
  /// |p - start| + d(p, goal): a lower bound on any path's cost through p.
  double heuristic(const map::Point& p) const;
  Ellipse bounding_ellipse(double cost) const;
  const PlanningRegion& region_;
  std::shared_ptr<SampleCounter> counter_;
  ompl::RNG rng_;
  map::Point start_, g1_, g2_, mid_;  // the goal runs from g1 to g2
  double half_ = 0;                   // half the goal's length
  double c_min_ = 0;                  // the straight line's cost to the goal
};

/// Path length, with the region's informed sampler.
class RegionPathLengthObjective : public ompl::base::PathLengthOptimizationObjective {
 public:
  RegionPathLengthObjective(const ompl::base::SpaceInformationPtr& si, const PlanningRegion& region,
                            std::shared_ptr<SampleCounter> counter, std::uint32_t seed);
  ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ompl::base::ProblemDefinitionPtr& pdef, unsigned int max_calls) const override;

 private:
  const PlanningRegion& region_;
  std::shared_ptr<SampleCounter> counter_;
  std::uint32_t seed_;
};

}  // namespace snav::geometric
