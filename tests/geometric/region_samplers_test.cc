#include "geometric/region_samplers.h"

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "geometric/space_setup.h"
#include "geometric/validity_checkers.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::geometric {
namespace {

TEST(RegionInformedSampler, SamplesInsideTheRegionAndTheEllipseAndCountsThem) {
  const map::GlobalMap m =
      map::GlobalMap::build(sgraph::parse_scene(test::two_room_scene(), "t.yaml").scene);
  const PlanningRegion region = PlanningRegion::from_map(m, {1, 2}, {100}, 0.3);
  SpaceSetup setup = make_space(m, {&region, Validity::Region, 0.2, 0.02, 3});
  ompl::base::ScopedState<> a(setup.si->getStateSpace()), b(setup.si->getStateSpace());
  a[0] = 1.0, a[1] = 1.0, b[0] = 7.0, b[1] = 1.0;
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(setup.si);
  pdef->setStartAndGoalStates(a, b);
  auto counter = std::make_shared<SampleCounter>();
  pdef->setOptimizationObjective(
      std::make_shared<RegionPathLengthObjective>(setup.si, region, counter, 9));
  RegionInformedSampler sampler(pdef, 100, region, counter, 9);
  ompl::base::ScopedState<> s(setup.si->getStateSpace());
  const double c = 6.6;  // a best cost a little above the straight 6 m
  int got = 0;
  for (int k = 0; k < 5000; ++k) {
    if (!sampler.sampleUniform(s.get(), ompl::base::Cost(c))) continue;
    ++got;
    const map::Point p = to_point(s.get());
    ASSERT_TRUE(region.contains(p));
    ASSERT_LT(std::hypot(p.x() - 1, p.y() - 1) + std::hypot(p.x() - 7, p.y() - 1), c);
  }
  EXPECT_GT(got, 4000);
  EXPECT_EQ(counter->samples.load(), got);
  // With the best cost at the straight line there is nothing left to sample.
  EXPECT_FALSE(sampler.sampleUniform(s.get(), ompl::base::Cost(6.0)));
  EXPECT_LT(sampler.getInformedMeasure(ompl::base::Cost(c)), region.area());
}

}  // namespace
}  // namespace snav::geometric
