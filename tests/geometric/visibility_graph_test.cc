#include "geometric/visibility_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "snav/geometric/path_shortener.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::geometric {
namespace {

TEST(VisibilityGraph, StraightLineInAnOpenRoom) {
  map::MultiPolygon free{map::rectangle(0, 0, 10, 5)};
  const VisibilityGraph vg(free, 0.5);
  EXPECT_NEAR(*vg.shortest(map::Point(1, 1), map::Point(9, 4)), std::hypot(8.0, 3.0), 1e-9);
  EXPECT_FALSE(vg.shortest(map::Point(0.2, 1), map::Point(9, 4)));  // no clearance at the start
}

TEST(VisibilityGraph, AroundAnLShapedCornerByHand) {
  // An L: [0,4]x[0,1] joined with [3,4]x[0,4]. A point robot (r = 0) from (0.5, 0.5) to
  // (3.5, 3.5) turns at the inner corner (3, 1).
  map::MultiPolygon a{map::rectangle(0, 0, 4, 1)}, l;
  boost::geometry::union_(a, map::rectangle(3, 0, 4, 4), l);
  const VisibilityGraph point(l, 0.0);
  const double want = std::hypot(2.5, 0.5) + std::hypot(0.5, 2.5);
  EXPECT_NEAR(*point.shortest(map::Point(0.5, 0.5), map::Point(3.5, 3.5)), want, 1e-9);
  // A disc of radius 0.25 wraps the corner on a quarter-circle arc: the length is the two
  // tangents plus the arc (computed by hand below), to the arc's polygon approximation.
  const VisibilityGraph disc(l, 0.25);
  const double r = 0.25;
  auto tangent = [r](double dx, double dy, double& len, double& ang) {
    const double d = std::hypot(dx, dy);
    len = std::sqrt(d * d - r * r);
    ang = std::atan2(dy, dx);
  };
  // From the start to the corner (3,1): tangent length and the contact angle.
  double l1, a1, l2, a2;
  tangent(3 - 0.5, 1 - 0.5, l1, a1);
  tangent(3 - 3.5, 1 - 3.5, l2, a2);
  const double theta1 = a1 - std::asin(r / std::hypot(2.5, 0.5));  // direction of tangent 1
  const double theta2 = a2 + M_PI + std::asin(r / std::hypot(0.5, 2.5));
  const double turn = std::abs(theta2 - theta1);
  const double exact = l1 + l2 + r * turn;
  const double got = *disc.shortest(map::Point(0.5, 0.5), map::Point(3.5, 3.5));
  EXPECT_NEAR(got, exact, 1e-3);
  EXPECT_LE(got, exact + 1e-9);  // chords inside the arc: never longer than the true optimum
}

TEST(VisibilityGraph, NoPathThroughAGapNarrowerThanTheRobot) {
  const map::GlobalMap m =
      map::GlobalMap::build(sgraph::parse_scene(test::two_room_scene(), "t.yaml").scene);
  const VisibilityGraph fits(m.free_space(), 0.2);
  const auto len = fits.shortest(map::Point(1, 1), map::Point(7, 1));
  ASSERT_TRUE(len);
  EXPECT_GT(*len, 6.0);
  const VisibilityGraph too_big(m.free_space(), 0.5);  // the doorway is 0.9 m wide
  EXPECT_FALSE(too_big.shortest(map::Point(1, 1), map::Point(7, 1)));
}

TEST(VisibilityGraph, OptimalPathIsValid) {
  const map::GlobalMap m =
      map::GlobalMap::build(sgraph::parse_scene(test::two_room_scene(), "t.yaml").scene);
  const VisibilityGraph vg(m.free_space(), 0.2);
  std::vector<map::Point> path;
  ASSERT_TRUE(
      vg.shortest(map::Point(1, 0.5), map::Point(7, 0.5), &path));  // must bend through the door
  EXPECT_GE(path.size(), 3u);
  EXPECT_TRUE(path_is_valid(m, path, 0.2 - 1e-3));
}

}  // namespace
}  // namespace snav::geometric
