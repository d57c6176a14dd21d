#include "snav/geometric/polyanya.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometric/mesh_geometry.h"

namespace snav::geometric {
namespace {

using map::Point;

map::Polygon ring(std::initializer_list<Point> clockwise) {
  map::Polygon p;
  for (const Point& q : clockwise) boost::geometry::append(p.outer(), q);
  boost::geometry::append(p.outer(), *clockwise.begin());
  return p;
}

TEST(MeshGeometry, OrientationWithItsTolerance) {
  EXPECT_EQ(orientation(Point(0, 0), Point(1, 0), Point(0.5, 1)), 1);
  EXPECT_EQ(orientation(Point(0, 0), Point(1, 0), Point(0.5, -1)), -1);
  EXPECT_EQ(orientation(Point(0, 0), Point(1, 0), Point(7, 1e-12)), 0);
  EXPECT_EQ(orientation(Point(0, 0), Point(0, 0), Point(7, 1)), 0);
}

TEST(MeshGeometry, DistanceThroughAnInterval) {
  const Point l(0, 0), r(2, 0);
  // Straight through when the line root-goal crosses the interval.
  EXPECT_NEAR(distance_through(Point(1, -1), l, r, Point(1, 3)), 4.0, 1e-12);
  // Round the nearer end when it passes beside it.
  EXPECT_NEAR(distance_through(Point(1, -1), l, r, Point(5, 1)),
              std::hypot(1.0, 1.0) + std::hypot(3.0, 1.0), 1e-12);
  // A goal on the root's side: the way touches the interval, as a mirror image.
  EXPECT_NEAR(distance_through(Point(0.5, -1), l, r, Point(1.5, -1)), std::hypot(1.0, 2.0), 1e-12);
  // A root on the interval's end sees the goal straight.
  EXPECT_NEAR(distance_through(l, l, r, Point(3, 4)), 5.0, 1e-12);
}

TEST(MeshGeometry, LineMeetsSegment) {
  const Point p = line_meets_segment(Point(0, 0), Point(1, 1), Point(3, 0), Point(3, 10));
  EXPECT_NEAR(p.x(), 3.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
  const Point q = reflect(Point(1, 2), Point(0, 0), Point(5, 0));
  EXPECT_NEAR(q.y(), -2.0, 1e-12);
}

double cell_area(const NavigationMesh& mesh, const NavigationMesh::Cell& c) {
  double a = 0;
  for (std::size_t k = 0; k < c.v.size(); ++k)
    a += 0.5 *
         cross(Point(0, 0), mesh.vertices()[c.v[k]], mesh.vertices()[c.v[(k + 1) % c.v.size()]]);
  return a;
}

TEST(NavigationMesh, MeshesASquareWithAHole) {
  map::Polygon sq = ring({Point(0, 0), Point(0, 4), Point(4, 4), Point(4, 0)});
  sq.inners().push_back({Point(1, 1), Point(3, 1), Point(3, 3), Point(1, 3), Point(1, 1)});
  const NavigationMesh tris(map::MultiPolygon{sq}, false), cells(map::MultiPolygon{sq});
  EXPECT_EQ(tris.cells().size(), 8u);   // a ring of n + n vertices: 2n triangles
  EXPECT_EQ(cells.cells().size(), 4u);  // merged: four trapezoids round the hole
  for (const NavigationMesh* mesh : {&tris, &cells}) {
    EXPECT_EQ(mesh->vertices().size(), 8u);
    double area = 0;
    for (std::size_t c = 0; c < mesh->cells().size(); ++c) {
      const NavigationMesh::Cell& cell = mesh->cells()[c];
      area += cell_area(*mesh, cell);  // counter-clockwise: positive
      for (std::size_t k = 0; k < cell.v.size(); ++k) {
        const Point &a = mesh->vertices()[cell.v[k]],
                    &b = mesh->vertices()[cell.v[(k + 1) % cell.v.size()]],
                    &d = mesh->vertices()[cell.v[(k + 2) % cell.v.size()]];
        EXPECT_GE(orientation(a, b, d), 0) << "convex";
        if (cell.across[k] >= 0) {  // neighbours name each other across one edge
          const auto& o = mesh->cells()[cell.across[k]].across;
          EXPECT_NE(std::find(o.begin(), o.end(), static_cast<int>(c)), o.end());
        }
      }
    }
    EXPECT_NEAR(area, 12.0, 1e-12);                       // the hole left out
    EXPECT_EQ(mesh->locate(Point(2, 2)).size(), 0u);      // in the hole
    EXPECT_EQ(mesh->locate(Point(5, 2)).size(), 0u);      // outside
    EXPECT_GE(mesh->locate(Point(0, 0)).size(), 1u);      // on a corner
    EXPECT_EQ(mesh->locate(Point(0.5, 0.5)).size(), 2u);  // on a diagonal, in both meshes
    for (std::size_t v = 0; v < mesh->vertices().size(); ++v) EXPECT_TRUE(mesh->is_corner(int(v)));
  }
}

TEST(Polyanya, RoundAHoleOnTheShorterSide) {
  map::Polygon sq = ring({Point(0, 0), Point(0, 4), Point(4, 4), Point(4, 0)});
  sq.inners().push_back({Point(1, 1), Point(3, 1), Point(3, 2.5), Point(1, 2.5), Point(1, 1)});
  for (bool merge : {false, true}) {
    const NavigationMesh mesh(map::MultiPolygon{sq}, merge);
    const auto p = polyanya(mesh, Point(2, 0.5), Point(2, 3.5));
    ASSERT_TRUE(p);
    // Round the corners (1, 1) and (1, 2.5) or their mirror images (3, 1), (3, 2.5).
    EXPECT_NEAR(p->length, std::hypot(1.0, 0.5) + 1.5 + std::hypot(1.0, 1.0), 1e-9);
    ASSERT_EQ(p->points.size(), 4u);
    EXPECT_NEAR(std::abs(p->points[1].x() - 2), 1.0, 1e-12);
    EXPECT_GT(p->expanded, 0);
    // In one triangle's reach: straight, and nothing outside the mesh.
    EXPECT_NEAR(polyanya(mesh, Point(0.2, 0.2), Point(0.5, 0.3))->length, std::hypot(0.3, 0.1),
                1e-12);
    EXPECT_FALSE(polyanya(mesh, Point(2, 2), Point(2, 3.5)));
  }
}

TEST(Polyanya, NoPathBetweenPiecesOfTheFreeSpace) {
  const map::MultiPolygon two{ring({Point(0, 0), Point(0, 1), Point(1, 1), Point(1, 0)}),
                              ring({Point(2, 0), Point(2, 1), Point(3, 1), Point(3, 0)})};
  const NavigationMesh mesh(two);
  EXPECT_FALSE(polyanya(mesh, Point(0.5, 0.5), Point(2.5, 0.5)));
  EXPECT_TRUE(polyanya(mesh, Point(2.2, 0.5), Point(2.5, 0.9)));
}

// A comb: the shortest way from the first tooth's bottom to the last's climbs out, runs
// along the spine and drops in again, touching the teeth's corners in order.
TEST(Polyanya, ThroughAComb) {
  map::MultiPolygon comb{ring({Point(0, 0), Point(0, 5), Point(9, 5), Point(9, 0)})};
  for (int k = 0; k < 4; ++k) {
    map::MultiPolygon out;
    boost::geometry::difference(
        comb,
        ring({Point(1 + 2 * k, 0), Point(1 + 2 * k, 4), Point(2 + 2 * k, 4), Point(2 + 2 * k, 0)}),
        out);
    comb = out;
  }
  for (bool merge : {false, true}) {
    const NavigationMesh mesh(comb, merge);
    const auto p = polyanya(mesh, Point(0.5, 0.5), Point(8.5, 0.5));
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->length, 2 * std::hypot(0.5, 3.5) + 7.0, 1e-9);  // (1,4) to (8,4) straight
  }
}

}  // namespace
}  // namespace snav::geometric
