#include "geometric/space_setup.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>

#include "geometric/validity_checkers.h"

namespace snav::geometric {

namespace ob = ompl::base;

SpaceSetup make_space(const map::GlobalMap& map, const SpaceSpec& spec) {
  if (!spec.region) throw std::invalid_argument("a planning space needs a region");
  const PlanningRegion& region = *spec.region;
  const Validity validity = spec.validity;
  const double radius = spec.radius, motion_resolution = spec.motion_resolution;
  const std::uint32_t seed = spec.seed;
  const PlanningRegion* valid_region = spec.valid_region;
  SpaceSetup out;
  out.counter = std::make_shared<SampleCounter>();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  const map::Box& b = region.bounds();
  bounds.setLow(0, b.min_corner().x());
  bounds.setHigh(0, b.max_corner().x());
  bounds.setLow(1, b.min_corner().y());
  bounds.setHigh(1, b.max_corner().y());
  space->setBounds(bounds);
  const PlanningRegion* r = &region;
  auto counter = out.counter;
  space->setStateSamplerAllocator([r, counter, seed](const ob::StateSpace* s) {
    return std::make_shared<RegionStateSampler>(s, *r, counter, seed);
  });
  const double extent = std::max(space->getMaximumExtent(), 1e-9);
  space->setLongestValidSegmentFraction(std::min(1.0, motion_resolution / extent));

  out.si = std::make_shared<ob::SpaceInformation>(space);
  if (validity == Validity::Sdf) {
    auto c = std::make_shared<SdfValidityChecker>(out.si, map, radius, map.sdf().resolution());
    out.si->setStateValidityChecker(c);
    out.validity_checks = [c] { return c->checks(); };
  } else {
    const PlanningRegion& valid = valid_region ? *valid_region : region;
    auto c = std::make_shared<RegionValidityChecker>(out.si, valid, radius);
    out.si->setStateValidityChecker(c);
    out.si->setMotionValidator(std::make_shared<RegionMotionValidator>(out.si, valid, radius));
    out.validity_checks = [c] { return c->checks(); };
  }
  out.si->setup();
  return out;
}

}  // namespace snav::geometric
