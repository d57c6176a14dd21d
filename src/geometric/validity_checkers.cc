#include "geometric/validity_checkers.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace snav::geometric {

map::Point to_point(const ompl::base::State* s) {
  const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
  return map::Point(v->values[0], v->values[1]);
}

SdfValidityChecker::SdfValidityChecker(const ompl::base::SpaceInformationPtr& si, const map::GlobalMap& map,
                                       double radius, double margin)
    : ompl::base::StateValidityChecker(si), sdf_(map.sdf()), need_(radius + margin) {}

bool SdfValidityChecker::isValid(const ompl::base::State* s) const {
  ++checks_;
  const map::Point p = to_point(s);
  return sdf_.distance(p.x(), p.y()) >= need_;
}

double SdfValidityChecker::clearance(const ompl::base::State* s) const {
  const map::Point p = to_point(s);
  return sdf_.distance(p.x(), p.y()) - need_;
}

RegionValidityChecker::RegionValidityChecker(const ompl::base::SpaceInformationPtr& si, const PlanningRegion& region,
                                             double radius)
    : ompl::base::StateValidityChecker(si), region_(region), radius_(radius) {}

bool RegionValidityChecker::isValid(const ompl::base::State* s) const {
  ++checks_;
  return region_.clearance(to_point(s)) >= radius_;
}

double RegionValidityChecker::clearance(const ompl::base::State* s) const {
  return region_.clearance(to_point(s)) - radius_;
}

}  // namespace snav::geometric
