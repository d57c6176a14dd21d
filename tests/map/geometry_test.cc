#include "snav/map/geometry.h"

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

// The balanced union is the same set as adding one part at a time, holes included.
TEST(Geometry, UnionOfManyPartsIsTheSequentialUnion) {
  std::vector<Polygon> parts;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 5; ++j)
      if ((i + j) % 3 != 0 || i == 3) parts.push_back(square(i * 1.0, j * 1.0, 0.55));
  std::vector<const Polygon*> ptrs;
  MultiPolygon seq;
  for (const Polygon& p : parts) {
    ptrs.push_back(&p);
    MultiPolygon next;
    bg::union_(seq, p, next);
    seq = next;
  }
  const MultiPolygon u = union_of(ptrs);
  EXPECT_NEAR(bg::area(u), bg::area(seq), 1e-9);
  EXPECT_EQ(u.size(), seq.size());
  MultiPolygon sym;
  bg::sym_difference(u, seq, sym);
  EXPECT_NEAR(bg::area(sym), 0.0, 1e-9);
  EXPECT_TRUE(union_of({}).empty());
  EXPECT_NEAR(bg::area(union_of({&parts[0]})), 1.1 * 1.1, 1e-12);
}

}  // namespace
}  // namespace snav::map
