#include "snav/geometric/exact_optimum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "snav/eval/planner_benchmark.h"
#include "snav/geometric/path_shortener.h"
#include "geometric/visibility_graph.h"
#include "snav/sgraph/grid_building.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::geometric {
namespace {

double polyline_length(const std::vector<map::Point>& p) {
  double l = 0;
  for (std::size_t k = 1; k < p.size(); ++k)
    l += std::hypot(p[k].x() - p[k - 1].x(), p[k].y() - p[k - 1].y());
  return l;
}

map::GlobalMap grid_map(int rows, int cols, std::uint32_t seed, bool centred = false,
                        double extra = 0.3) {
  sgraph::GridBuildingSpec g;
  g.rows = rows;
  g.cols = cols;
  g.seed = seed;
  g.centred_doors = centred;
  g.extra_doorways = extra;
  return map::GlobalMap::build(sgraph::make_grid_building(g));
}

TEST(ExactOptimum, StraightLineInAnOpenRoom) {
  const map::MultiPolygon free{map::rectangle(0, 0, 10, 5)};
  const ExactOptimum opt(free, 0.5);
  std::vector<map::Point> path;
  EXPECT_NEAR(*opt.shortest(map::Point(1, 1), map::Point(9, 4), &path), std::hypot(8.0, 3.0), 1e-9);
  EXPECT_EQ(path.size(), 2u);
  EXPECT_FALSE(opt.shortest(map::Point(0.2, 1), map::Point(9, 4)));  // no clearance at the start
  EXPECT_FALSE(opt.shortest(map::Point(1, 1), map::Point(20, 4)));   // the goal is outside
}

TEST(ExactOptimum, AroundAnLShapedCornerByHand) {
  // An L: [0,4]x[0,1] joined with [3,4]x[0,4]. A point robot from (0.5, 0.5) to (3.5, 3.5)
  // turns at the inner corner (3, 1).
  map::MultiPolygon a{map::rectangle(0, 0, 4, 1)}, l;
  boost::geometry::union_(a, map::rectangle(3, 0, 4, 4), l);
  const ExactOptimum point(l, 0.0);
  std::vector<map::Point> path;
  const double want = std::hypot(2.5, 0.5) + std::hypot(0.5, 2.5);
  EXPECT_NEAR(*point.shortest(map::Point(0.5, 0.5), map::Point(3.5, 3.5), &path), want, 1e-9);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_NEAR(path[1].x(), 3.0, 1e-12);
  EXPECT_NEAR(path[1].y(), 1.0, 1e-12);
  // Start and goal on the boundary, at a vertex and on an edge: still found, the same way.
  EXPECT_NEAR(*point.shortest(map::Point(0, 0), map::Point(4, 4)),
              std::hypot(3.0, 1.0) + std::hypot(1.0, 3.0), 1e-9);
  EXPECT_NEAR(*point.shortest(map::Point(0, 0.5), map::Point(3.5, 4)),
              std::hypot(3.0, 0.5) + std::hypot(0.5, 3.0), 1e-9);
  // A disc of radius 0.25 wraps the corner on a quarter-circle arc: two tangents plus the
  // arc, to the arc's polygon approximation, never longer than the true length.
  const ExactOptimum disc(l, 0.25);
  const double r = 0.25, d = std::hypot(2.5, 0.5);
  const double tangent = std::sqrt(d * d - r * r);
  // By symmetry both tangents are equal; the arc turns through the angle between them.
  const double a1 = std::atan2(0.5, 2.5) - std::asin(r / d);
  const double a2 = std::atan2(2.5, 0.5) + std::asin(r / d);
  const double exact = 2 * tangent + r * (a2 - a1);
  const double got = *disc.shortest(map::Point(0.5, 0.5), map::Point(3.5, 3.5));
  EXPECT_NEAR(got, exact, 1e-3);
  EXPECT_LE(got, exact + 1e-9);
}

TEST(ExactOptimum, NoPathThroughAGapNarrowerThanTheRobot) {
  const map::GlobalMap m =
      map::GlobalMap::build(sgraph::parse_scene(test::two_room_scene(), "t.yaml").scene);
  const ExactOptimum fits(m.free_space(), 0.2);
  std::vector<map::Point> path;
  const auto len = fits.shortest(map::Point(1, 0.5), map::Point(7, 0.5), &path);
  ASSERT_TRUE(len);
  EXPECT_GT(*len, 6.0);
  EXPECT_GE(path.size(), 3u);  // it bends through the doorway
  EXPECT_TRUE(path_is_valid(m, path, 0.2 - 1e-3));
  const ExactOptimum too_big(m.free_space(), 0.5);  // the doorway is 0.9 m wide
  EXPECT_FALSE(too_big.shortest(map::Point(1, 1), map::Point(7, 1)));
}

// Two rooms whose walls line up and no doorway: the shrunk rooms' top edges are collinear.
// The old visibility test took the segment along both edges across the wall for a way.
TEST(ExactOptimum, NoWayAlongCollinearEdgesAcrossAWall) {
  const map::MultiPolygon free{map::rectangle(0, 0, 4, 3), map::rectangle(4.2, 0, 8, 3)};
  const map::Point s(0.5, 2.7), g(7.5, 2.7);
  EXPECT_FALSE(ExactOptimum(free, 0.2).shortest(s, g));
  EXPECT_FALSE(VisibilityGraph(free, 0.2).shortest(s, g));
  // With a corridor below them both find the way round, and it stays in the rooms.
  map::MultiPolygon u;
  boost::geometry::union_(free, map::rectangle(0, -2, 8, 0.5), u);
  const ExactOptimum opt(u, 0.2);
  const VisibilityGraph vg(u, 0.2);
  std::vector<map::Point> path;
  const auto a = opt.shortest(s, g, &path);
  ASSERT_TRUE(a);
  EXPECT_NEAR(*a, *vg.shortest(s, g), 1e-9);
  EXPECT_GT(*a, 8.0);  // round the wall's end in the corridor: the straight line is 7 m
  EXPECT_GE(path.size(), 4u);
}

// The large building's b_s5 -> b_n8 query: the old optimum ran along the tops of b_s5 and
// b_s6 through the wall between them. Checked here with the map's own clearance test.
TEST(ExactOptimum, StaysInTheRoomsOfTheLargeBuilding) {
  const map::GlobalMap m = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/large_building.yaml").scene);
  const ExactOptimum opt(m.free_space(), 0.2);
  const auto s = m.room(33), g = m.room(40);  // b_s5, b_n8
  ASSERT_TRUE(s && g);
  std::vector<map::Point> path;
  const auto len = opt.shortest(s->center, g->center, &path);
  ASSERT_TRUE(len);
  EXPECT_TRUE(path_is_valid(m, path, 0.2 - 1e-3));
  EXPECT_NEAR(*len, polyline_length(path), 1e-9);
  // Every random query of the building, too.
  const auto pairs = eval::random_pairs(m, 150, 3, 0.25);
  for (const auto& q : pairs) {
    ASSERT_TRUE(opt.shortest(q.start, q.goal, &path));
    EXPECT_TRUE(path_is_valid(m, path, 0.2 - 1e-3)) << q.start_room << " -> " << q.goal_room;
  }
}

// Grids line up every wall: the shrunk edges of a whole row or column are collinear.
TEST(ExactOptimum, PathsAreValidOnAlignedGrids) {
  for (std::uint32_t seed : {1u, 2u, 3u})
    for (bool centred : {false, true}) {
      const map::GlobalMap m = grid_map(6, 6, seed, centred);
      const ExactOptimum opt(m.free_space(), 0.2);
      std::vector<map::Point> path;
      for (const auto& q : eval::random_pairs(m, 80, seed, 0.25)) {
        const auto len = opt.shortest(q.start, q.goal, &path);
        ASSERT_TRUE(len) << "every room of a grid is reachable";
        EXPECT_TRUE(path_is_valid(m, path, 0.2 - 1e-3))
            << "seed " << seed << (centred ? " centred" : "") << ": " << q.start_room << " -> "
            << q.goal_room;
        EXPECT_NEAR(*len, polyline_length(path), 1e-9);
        EXPECT_GE(*len, boost::geometry::distance(q.start, q.goal) - 1e-9);
      }
    }
}

// Two independent exact methods on one shrunk space must agree: the mesh search and the
// visibility graph over every pair of reflex vertices (16 points a circle keeps it small).
void expect_agreement(const map::MultiPolygon& free, double radius, int queries, std::uint32_t seed,
                      const std::string& what) {
  const ExactOptimum opt(free, radius, 16);
  const VisibilityGraph vg(free, radius, 16);
  map::Box box;
  boost::geometry::envelope(free, box);
  std::mt19937 rng(seed);
  auto coord = [&](double lo, double hi) { return lo + (hi - lo) * (rng() / 4294967296.0); };
  int found = 0;
  for (int k = 0; k < queries; ++k) {
    const map::Point s(coord(box.min_corner().x(), box.max_corner().x()),
                       coord(box.min_corner().y(), box.max_corner().y()));
    const map::Point g(coord(box.min_corner().x(), box.max_corner().x()),
                       coord(box.min_corner().y(), box.max_corner().y()));
    if (!vg.has_clearance(s) || !vg.has_clearance(g)) continue;
    const auto a = opt.shortest(s, g), b = vg.shortest(s, g);
    ASSERT_EQ(a.has_value(), b.has_value()) << what << " query " << k;
    if (a) {
      EXPECT_NEAR(*a, *b, 1e-7) << what << " query " << k;
      ++found;
    }
  }
  EXPECT_GT(found, queries / 10) << what;
}

TEST(ExactOptimum, AgreesWithTheVisibilityGraphOnRandomObstacleFields) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    auto u = [&](double lo, double hi) { return lo + (hi - lo) * (rng() / 4294967296.0); };
    map::MultiPolygon free{map::rectangle(0, 0, 12, 8)};
    for (int k = 0; k < 9; ++k) {  // boxes and rotated squares cut out, some touching the wall
      const double cx = u(0, 12), cy = u(0, 8), h = u(0.2, 1.2), a = u(0, 3.14159);
      map::Polygon o;
      for (int c = 0; c <= 4; ++c) {
        const double t = a - c * M_PI / 2;  // clockwise
        boost::geometry::append(o.outer(), map::Point(cx + h * std::cos(t), cy + h * std::sin(t)));
      }
      map::MultiPolygon cut;
      boost::geometry::difference(free, o, cut);
      free = cut;
    }
    expect_agreement(free, seed % 2 ? 0.2 : 0.0, 60, seed, "field " + std::to_string(seed));
  }
}

TEST(ExactOptimum, AgreesWithTheVisibilityGraphOnGridBuildings) {
  for (std::uint32_t seed : {4u, 5u}) {
    const map::GlobalMap m = grid_map(3, 3, seed, seed == 5, 0.5);
    expect_agreement(m.free_space(), 0.2, 60, seed, "grid seed " + std::to_string(seed));
  }
  const map::GlobalMap paper = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml").scene);
  expect_agreement(paper.free_space(), 0.2, 60, 9, "paper map");
}

}  // namespace
}  // namespace snav::geometric
