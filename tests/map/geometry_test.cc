#include "map/geometry.h"

#include <gtest/gtest.h>

namespace snav::map {
namespace {

TEST(Geometry, ClipToHalfPlaneKeepsTheInsideExactly) {
  const Polygon sq = square(0, 0, 1);
  const Polygon half = clip_to_half_plane(sq, {1, 0, -0.25});  // x >= 0.25
  EXPECT_NEAR(bg::area(half), 0.75 * 2, 1e-12);
  EXPECT_TRUE(clip_to_half_plane(sq, {1, 0, -5}).outer().empty());  // x >= 5: nothing left
}

TEST(Geometry, ConvexMinWidth) {
  EXPECT_NEAR(convex_min_width(square(3, 4, 0.5)), 1.0, 1e-12);
  Polygon thin;
  for (Point p : {Point(0, 0), Point(0, 0.1), Point(5, 0.1), Point(5, 0), Point(0, 0)})
    bg::append(thin.outer(), p);
  EXPECT_NEAR(convex_min_width(thin), 0.1, 1e-12);
  Polygon tri;
  for (Point p : {Point(0, 0), Point(0, 2), Point(2, 0), Point(0, 0)}) bg::append(tri.outer(), p);
  EXPECT_NEAR(convex_min_width(tri), std::sqrt(2.0), 1e-12);  // height onto the hypotenuse
}

}  // namespace
}  // namespace snav::map
