// OMPL state validity for a disc robot of radius r in the plane (state: RealVectorStateSpace(2)).
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>

#include <atomic>

#include "snav/geometric/planning_region.h"
#include "snav/map/global_map.h"

namespace snav::geometric {

/// Valid where the map's SDF is at least r + margin. The margin (default one SDF cell, the
/// SDF's error bound) keeps SDF-valid states valid under the exact test.
class SdfValidityChecker : public ompl::base::StateValidityChecker {
 public:
  SdfValidityChecker(const ompl::base::SpaceInformationPtr& si, const map::GlobalMap& map,
                     double radius, double margin);
  bool isValid(const ompl::base::State* s) const override;
  double clearance(const ompl::base::State* s) const override;
  long checks() const { return checks_; }

 private:
  const map::SignedDistanceField& sdf_;
  double need_;
  mutable long checks_ = 0;
};

/// Valid where the point lies in the planning region (room contours and passages) with
/// exact clearance >= r: the cheaper check of the restricted modes.
class RegionValidityChecker : public ompl::base::StateValidityChecker {
 public:
  RegionValidityChecker(const ompl::base::SpaceInformationPtr& si, const PlanningRegion& region,
                        double radius);
  bool isValid(const ompl::base::State* s) const override;
  double clearance(const ompl::base::State* s) const override;
  long checks() const { return checks_; }

 private:
  const PlanningRegion& region_;
  double radius_;
  mutable long checks_ = 0;
};

/// Exact motion check for Region validity: the segment keeps clearance from every nearby
/// wall (segment-to-segment distance) and stays in the region; far cheaper than checking
/// states every few centimetres.
class RegionMotionValidator : public ompl::base::MotionValidator {
 public:
  RegionMotionValidator(const ompl::base::SpaceInformationPtr& si, const PlanningRegion& region,
                        double radius);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  const PlanningRegion& region_;
  double radius_;
};

/// The point of a RealVectorStateSpace(2) state.
map::Point to_point(const ompl::base::State* s);

}  // namespace snav::geometric
