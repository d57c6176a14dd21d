#include "geometric/validity_checkers.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace snav::geometric {

map::Point to_point(const ompl::base::State* s) {
  const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
  return map::Point(v->values[0], v->values[1]);
}

SdfValidityChecker::SdfValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                       const map::GlobalMap& map, double radius, double margin)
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

RegionValidityChecker::RegionValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                             const PlanningRegion& region, double radius)
    : ompl::base::StateValidityChecker(si), region_(region), radius_(radius) {}

bool RegionValidityChecker::isValid(const ompl::base::State* s) const {
  ++checks_;
  return region_.clearance(to_point(s)) >= radius_;
}

double RegionValidityChecker::clearance(const ompl::base::State* s) const {
  return region_.clearance(to_point(s)) - radius_;
}

}  // namespace snav::geometric

namespace snav::geometric {

RegionMotionValidator::RegionMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                             const PlanningRegion& region, double radius)
    : ompl::base::MotionValidator(si), region_(region), radius_(radius) {}

bool RegionMotionValidator::checkMotion(const ompl::base::State* s1,
                                        const ompl::base::State* s2) const {
  const map::Point a = to_point(s1), b = to_point(s2);
  // Region pieces are at least a few centimetres across: membership every 5 cm is enough
  // to notice a segment leaving the region through a doorway that is not on the route.
  const bool ok = si_->isValid(s2) && region_.segment_clear(a, b, radius_, 0.05);
  ok ? ++valid_ : ++invalid_;
  return ok;
}

bool RegionMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                        std::pair<ompl::base::State*, double>& last_valid) const {
  if (checkMotion(s1, s2)) return true;
  // Bisect for the last valid point, as the discrete validator reports it.
  const map::Point a = to_point(s1), b = to_point(s2);
  double lo = 0, hi = 1;
  for (int k = 0; k < 20; ++k) {
    const double mid = 0.5 * (lo + hi);
    const map::Point m(a.x() + mid * (b.x() - a.x()), a.y() + mid * (b.y() - a.y()));
    (region_.clearance(m) >= radius_ && region_.segment_clear(a, m, radius_, 0.05) ? lo : hi) = mid;
  }
  if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
  last_valid.second = lo;
  return false;
}

}  // namespace snav::geometric
