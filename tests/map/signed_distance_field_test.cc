#include "snav/map/signed_distance_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace snav::map {
namespace {

Polygon rect(double x0, double y0, double x1, double y1) {
  Polygon p;
  bg::append(p.outer(), Point(x0, y0));
  bg::append(p.outer(), Point(x0, y1));
  bg::append(p.outer(), Point(x1, y1));
  bg::append(p.outer(), Point(x1, y0));
  bg::append(p.outer(), Point(x0, y0));
  return p;
}

// Exact signed distance to the rectangle's boundary.
double analytic(double x, double y, double x0, double y0, double x1, double y1) {
  const bool in = x > x0 && x < x1 && y > y0 && y < y1;
  if (in) return std::min({x - x0, x1 - x, y - y0, y1 - y});
  const double dx = std::max({x0 - x, 0.0, x - x1}), dy = std::max({y0 - y, 0.0, y - y1});
  return -std::hypot(dx, dy);
}

TEST(DistanceTransform1D, MatchesBruteForce) {
  std::vector<double> f = {1e18, 0, 1e18, 1e18, 1e18, 0, 1e18, 1e18};
  std::vector<double> z, out;
  std::vector<int> v;
  distance_transform_1d(f, z, v, out);
  const std::vector<double> want = {1, 0, 1, 4, 1, 0, 1, 4};
  for (std::size_t k = 0; k < f.size(); ++k) EXPECT_DOUBLE_EQ(out[k], want[k]) << k;
}

class SdfAgainstAnalytic : public ::testing::TestWithParam<double> {};

TEST_P(SdfAgainstAnalytic, ErrorBelowOneCell) {
  const double res = GetParam();
  MultiPolygon free;
  free.push_back(rect(0.0, 0.0, 4.0, 3.0));
  const SignedDistanceField f =
      SignedDistanceField::build(free, Box(Point(-1, -1), Point(5, 4)), res);
  double worst = 0;
  for (std::size_t j = 0; j < f.height(); ++j) {
    for (std::size_t i = 0; i < f.width(); ++i) {
      const double x = f.origin().x() + i * res, y = f.origin().y() + j * res;
      worst = std::max(worst, std::abs(f.cell(i, j) - analytic(x, y, 0, 0, 4, 3)));
    }
  }
  EXPECT_LT(worst, res) << "worst error " << worst << " at resolution " << res;
  // Interpolated queries between cells too.
  for (double x = -0.7; x < 4.7; x += 0.173)
    for (double y = -0.7; y < 3.7; y += 0.191)
      EXPECT_NEAR(f.distance(x, y), analytic(x, y, 0, 0, 4, 3), res);
}

INSTANTIATE_TEST_SUITE_P(Resolutions, SdfAgainstAnalytic, ::testing::Values(0.1, 0.05, 0.02));

TEST(SignedDistanceField, SignsAndGridSize) {
  MultiPolygon free;
  free.push_back(rect(0, 0, 2, 1));
  const SignedDistanceField f =
      SignedDistanceField::build(free, Box(Point(-0.5, -0.5), Point(2.5, 1.5)), 0.05);
  EXPECT_EQ(f.width(), 60u);
  EXPECT_EQ(f.height(), 40u);
  EXPECT_GT(f.distance(1.0, 0.5), 0.4);
  EXPECT_LT(f.distance(-0.3, 0.5), -0.2);
  EXPECT_LT(f.distance(10.0, 0.5), -7.0);  // beyond the grid: still a negative lower bound
  EXPECT_EQ(f.memory_bytes(), 60u * 40u * sizeof(float));
}

TEST(SignedDistanceField, HoleIsOutside) {
  Polygon ring = rect(0, 0, 4, 4);
  Polygon::ring_type hole;
  for (Point p : {Point(1, 1), Point(3, 1), Point(3, 3), Point(1, 3), Point(1, 1)})
    hole.push_back(p);
  ring.inners().push_back(hole);
  bg::correct(ring);
  MultiPolygon free;
  free.push_back(ring);
  const SignedDistanceField f =
      SignedDistanceField::build(free, Box(Point(-1, -1), Point(5, 5)), 0.05);
  EXPECT_LT(f.distance(2.0, 2.0), -0.9);
  EXPECT_NEAR(f.distance(0.5, 2.0), 0.5, 0.05);
}

}  // namespace
}  // namespace snav::map
