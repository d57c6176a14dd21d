#include "snav/geometric/path_tightening.h"

#include <gtest/gtest.h>

#include <cmath>

#include "snav/geometric/geometric_planner.h"

namespace snav::geometric {
namespace {

namespace bg = boost::geometry;
using map::Point;

// A disc of radius 0.2 around the unit square [0, 1] x [0, 1]: a motion is valid when the
// segment stays 0.2 m from the square.
constexpr double kRadius = 0.2;
bool clear_of_square(const Point& a, const Point& b) {
  map::Polygon square;
  bg::read_wkt("POLYGON((0 0,0 1,1 1,1 0,0 0))", square);
  return bg::distance(map::Segment(a, b), square) >= kRadius;
}

bool all_clear(const std::vector<Point>& p) {
  for (std::size_t k = 1; k < p.size(); ++k)
    if (!clear_of_square(p[k - 1], p[k])) return false;
  return true;
}

// From (-0.5, 0.5) to (0.5, 1.5) the straight line touches the corner (0, 1): the shortest
// path runs on the two tangents to the 0.2 m circle round the corner and the arc between.
double optimum_round_the_corner() {
  const double d = std::sqrt(0.5), tangent = std::sqrt(d * d - kRadius * kRadius);
  const double arc = M_PI - 2 * std::acos(kRadius / d);
  return 2 * tangent + kRadius * arc;
}

const std::vector<Point> kDetour{Point(-0.5, 0.5), Point(-0.5, 2), Point(0.5, 1.5)};

TEST(StringPull, DropsEveryVertexAStraightLineCanSkip) {
  const std::vector<Point> zigzag{Point(-1, -1), Point(-2, 0), Point(-1, 2), Point(-3, 3)};
  const auto p = string_pull(zigzag, [](const Point&, const Point&) { return true; });
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(bg::equals(p.front(), zigzag.front()));
  EXPECT_TRUE(bg::equals(p.back(), zigzag.back()));
}

TEST(TightenPath, WrapsTheCornerWithinAMillimetreOfTheOptimum) {
  ASSERT_TRUE(all_clear(kDetour));
  const auto p = tighten_path(kDetour, clear_of_square);
  EXPECT_TRUE(all_clear(p));
  EXPECT_TRUE(bg::equals(p.front(), kDetour.front()));
  EXPECT_TRUE(bg::equals(p.back(), kDetour.back()));
  const double best = optimum_round_the_corner();
  EXPECT_GE(path_length(p), best - 1e-9);  // a valid polyline cannot beat the optimum
  EXPECT_LT(path_length(p), best + 1e-3) << "from " << path_length(kDetour);
}

TEST(TightenPath, ShortcuttingAloneStaysFarFromIt) {
  // What the final optimisation adds: pulling alone keeps the detour's vertex.
  const auto pulled = string_pull(kDetour, clear_of_square);
  EXPECT_GT(path_length(pulled), optimum_round_the_corner() + 0.1);
}

TEST(TightenPath, PastItsDeadlineItOnlyPulls) {
  const auto p = tighten_path(kDetour, clear_of_square, {}, std::chrono::steady_clock::now());
  EXPECT_TRUE(all_clear(p));
  EXPECT_LE(path_length(p), path_length(kDetour));
  EXPECT_NEAR(path_length(p), path_length(string_pull(kDetour, clear_of_square)), 1e-12);
}

TEST(TightenPath, NeverLongerAndAlwaysValidOnRandomDetours) {
  std::uint32_t s = 7;
  auto uniform = [&s](double lo, double hi) {
    s = s * 1664525u + 1013904223u;
    return lo + (hi - lo) * (s >> 8) / double(1u << 24);
  };
  for (int n = 0; n < 50; ++n) {
    // Start left of the square, end above it, through random waypoints far from it.
    std::vector<Point> path{Point(-0.6, uniform(-0.5, 0.8))};
    for (int k = 0; k < 4; ++k) path.emplace_back(uniform(-2, -0.3), uniform(1.3, 3));
    path.emplace_back(uniform(0, 2), 1.6);
    if (!all_clear(path)) continue;
    const auto p = tighten_path(path, clear_of_square);
    EXPECT_TRUE(all_clear(p)) << n;
    EXPECT_LE(path_length(p), path_length(path) + 1e-12) << n;
  }
}

TEST(TightenSettings, RefusedLoudly) {
  TightenSettings s;
  s.levels = -1;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.min_segment = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.bisections = 99;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace snav::geometric
