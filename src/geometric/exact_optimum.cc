#include "snav/geometric/exact_optimum.h"

#include <stdexcept>
#include <string>

#include "snav/geometric/polyanya.h"

namespace snav::geometric {

map::MultiPolygon shrink_free_space(const map::MultiPolygon& free, double radius,
                                    int points_per_circle) {
  if (!(radius >= 0)) throw std::invalid_argument("the optimum's radius must be >= 0");
  if (points_per_circle < 8)
    throw std::invalid_argument("the optimum needs 8 or more points per circle, got " +
                                std::to_string(points_per_circle));
  if (radius == 0) return free;
  namespace bs = boost::geometry::strategy::buffer;
  map::MultiPolygon out;
  boost::geometry::buffer(free, out, bs::distance_symmetric<double>(-radius), bs::side_straight(),
                          bs::join_round(points_per_circle), bs::end_flat(),
                          bs::point_circle(points_per_circle));
  return out;
}

ExactOptimum::ExactOptimum(const map::MultiPolygon& free_space, double radius,
                           int points_per_circle)
    : shrunk_(shrink_free_space(free_space, radius, points_per_circle)), mesh_(shrunk_) {}

std::optional<double> ExactOptimum::shortest(const map::Point& start, const map::Point& goal,
                                             std::vector<map::Point>* path) const {
  std::optional<MeshPath> p = polyanya(mesh_, start, goal);
  if (!p) return std::nullopt;
  if (path) *path = std::move(p->points);
  return p->length;
}

}  // namespace snav::geometric
