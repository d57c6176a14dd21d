// The OMPL space information shared by planning and path shortening: a 2D real vector
// space over the region's bounds, its sampler restricted to the region, and one of the
// validity checkers.
#pragma once

#include <ompl/base/SpaceInformation.h>

#include <memory>

#include "snav/geometric/geometric_planner.h"
#include "geometric/region_samplers.h"

namespace snav::geometric {

struct SpaceSetup {
  ompl::base::SpaceInformationPtr si;
  std::shared_ptr<SampleCounter> counter;
  std::function<long()> validity_checks;
};

/// Builds and sets up the space information for sampling in `spec.region` with its validity.
SpaceSetup make_space(const map::GlobalMap& map, const SpaceSpec& spec);

}  // namespace snav::geometric
