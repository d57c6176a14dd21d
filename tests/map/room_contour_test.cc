#include "snav/map/room_contour.h"

#include <gtest/gtest.h>

#include <cmath>

#include "snav/sgraph/scene_error.h"

namespace snav::map {
namespace {

sgraph::Plane plane_through(sgraph::Id id, double angle, double px, double py, bool flip = false) {
  double nx = std::cos(angle), ny = std::sin(angle), d = -(nx * px + ny * py);
  if (flip) nx = -nx, ny = -ny, d = -d;
  return {id, nx, ny, 0.0, d, {}};
}

// Intersection of the lines n1.p + d1 = 0 and n2.p + d2 = 0.
Point meet(const sgraph::Plane& a, const sgraph::Plane& b) {
  const double det = a.nx * b.ny - a.ny * b.nx;
  return Point((-a.d * b.ny + b.d * a.ny) / det, (-b.d * a.nx + a.d * b.nx) / det);
}

bool has_vertex(const Polygon& poly, const Point& p, double tol) {
  for (const Point& q : poly.outer())
    if (std::hypot(q.x() - p.x(), q.y() - p.y()) < tol) return true;
  return false;
}

sgraph::Room rect_room(double x0, double x1, double y0, double y1) {
  sgraph::Room r;
  r.id = 1;
  r.center = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  r.x_planes = {plane_through(1, 0, x0, 0), plane_through(2, 0, x1, 0)};
  r.y_planes = {plane_through(3, M_PI / 2, 0, y0), plane_through(4, M_PI / 2, 0, y1)};
  return r;
}

TEST(RoomContour, AxisAlignedRoomIsItsRectangle) {
  const RoomContour c = build_room_contour(rect_room(1, 5, 2, 4));
  EXPECT_NEAR(c.area, 8.0, 1e-12);
  for (Point p : {Point(1, 2), Point(5, 2), Point(5, 4), Point(1, 4)})
    EXPECT_TRUE(has_vertex(c.polygon, p, 1e-12));
}

TEST(RoomContour, NormalSignDoesNotMatter) {
  sgraph::Room r = rect_room(0, 4, 0, 3);
  r.x_planes[0] = plane_through(1, 0, 0, 0, true);
  r.y_planes[1] = plane_through(4, M_PI / 2, 0, 3, true);
  EXPECT_NEAR(build_room_contour(r).area, 12.0, 1e-12);
}

TEST(RoomContour, RotatedNoisyRoomHasTheCornersOfItsPlanes) {
  // A 4 x 3 room rotated by 7 degrees, each wall tilted and shifted a little, as S-Graphs gives.
  const double a = 7.0 * M_PI / 180.0;
  auto rot = [a](double x, double y) {
    return Point(std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y);
  };
  sgraph::Room r;
  r.id = 9;
  const Point c = rot(2, 1.5);
  r.center = {c.x(), c.y()};
  const Point w0 = rot(0.01, 1.5), w1 = rot(3.98, 1.5), w2 = rot(2, -0.02), w3 = rot(2, 3.01);
  r.x_planes = {plane_through(1, a + 0.004, w0.x(), w0.y()),
                plane_through(2, a - 0.003, w1.x(), w1.y(), true)};
  r.y_planes = {plane_through(3, a + M_PI / 2 + 0.002, w2.x(), w2.y()),
                plane_through(4, a + M_PI / 2 - 0.005, w3.x(), w3.y())};
  const RoomContour rc = build_room_contour(r);
  ASSERT_EQ(rc.polygon.outer().size(), 5u);  // closed quadrilateral
  for (const auto& [p, q] : {std::pair{0, 0}, {0, 1}, {1, 0}, {1, 1}}) {
    const Point corner = meet(r.x_planes[p], r.y_planes[q]);
    EXPECT_TRUE(has_vertex(rc.polygon, corner, 1e-9)) << corner.x() << ", " << corner.y();
  }
  EXPECT_NEAR(rc.area, 3.97 * 3.03, 0.05);
}

TEST(RoomContour, CorridorFromTwoPlanesAndLength) {
  sgraph::Room r;
  r.id = 4;
  r.center = {8.5, 7.0};
  r.length = {17.0, 1.6};
  r.y_planes = {plane_through(1, M_PI / 2, 0, 6.2), plane_through(2, M_PI / 2, 0, 7.8)};
  const RoomContour c = build_room_contour(r);
  EXPECT_TRUE(c.corridor);
  EXPECT_NEAR(c.area, 17.0 * 1.6, 1e-9);
  EXPECT_NEAR(c.box.min_corner().x(), 0.0, 1e-9);
  EXPECT_NEAR(c.box.max_corner().x(), 17.0, 1e-9);
  EXPECT_NEAR(c.box.min_corner().y(), 6.2, 1e-9);
}

TEST(RoomContour, TiltedCorridorCapsAreAcrossItsWalls) {
  sgraph::Room r;
  r.id = 5;
  const double a = 0.1;  // walls run along (cos a, sin a)
  r.center = {0, 0};
  r.length = {0, 10};
  r.x_planes = {plane_through(1, a + M_PI / 2, std::sin(a), -std::cos(a)),
                plane_through(2, a + M_PI / 2, -std::sin(a), std::cos(a))};
  // x-planes here have mostly-y normals; classification is the loader's concern, geometry is the
  // same.
  const RoomContour c = build_room_contour(r);
  EXPECT_NEAR(c.area, 2.0 * 10.0, 1e-9);
}

TEST(RoomContour, RefusesCentreOutsideItsPlanes) {
  sgraph::Room r = rect_room(0, 4, 0, 3);
  r.x_planes[1] = plane_through(2, 0, -1, 0);  // both x-walls left of the centre
  try {
    build_room_contour(r);
    FAIL();
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("not inside its own x-planes"), std::string::npos)
        << e.what();
  }
}

TEST(RoomContour, RefusesCentreOnAPlane) {
  sgraph::Room r = rect_room(0, 4, 0, 3);
  r.center = {0, 1.5};
  EXPECT_THROW(build_room_contour(r), sgraph::SceneError);
}

TEST(RoomContour, RefusesZeroArea) {
  sgraph::Room r = rect_room(0, 0.001, 0, 3);
  r.center = {0.0005, 1.5};
  try {
    build_room_contour(r);
    FAIL();
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("zero"), std::string::npos) << e.what();
  }
}


sgraph::Room outline_room(std::vector<sgraph::Vec2> contour,
                          std::vector<std::vector<sgraph::Vec2>> holes = {}) {
  sgraph::Room r;
  r.id = 7;
  r.contour = std::move(contour);
  r.holes = std::move(holes);
  r.center_given = false;
  return r;
}

std::string refusal(const sgraph::Room& r) {
  try {
    build_room_contour(r);
  } catch (const sgraph::SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(RoomContour, AnLShapedOutlineWithAColumnIsThatPolygon) {
  // Given counter-clockwise, with the first corner repeated at the end.
  const RoomContour c = build_room_contour(
      outline_room({{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 6}, {0, 6}, {0, 0}},
                   {{{1, 1}, {1.5, 1}, {1.5, 1.5}, {1, 1.5}}}));
  EXPECT_NEAR(c.area, 27.0 - 0.25, 1e-12);
  EXPECT_FALSE(c.convex);
  EXPECT_FALSE(c.corridor);
  EXPECT_EQ(c.polygon.inners().size(), 1u);
  // The chosen centre is well inside: not the centroid's side of the notch, not the column.
  EXPECT_TRUE(bg::within(c.center, c.polygon));
  EXPECT_GT(bg::distance(c.center, Point(3, 3)), 0.5);
  EXPECT_TRUE(build_room_contour(outline_room({{0, 0}, {2, 0}, {2, 1}, {0, 1}})).convex);
}

TEST(RoomContour, TheCentreOfAThinUShapeIsInsideIt) {
  // A U whose centroid lies in the gap between its arms.
  const RoomContour c = build_room_contour(outline_room(
      {{0, 0}, {5, 0}, {5, 5}, {4.6, 5}, {4.6, 0.4}, {0.4, 0.4}, {0.4, 5}, {0, 5}}));
  EXPECT_TRUE(bg::within(c.center, c.polygon));
}

TEST(RoomContour, RefusesOutlinesThatCrossThemselvesOrHolesOutside) {
  EXPECT_NE(refusal(outline_room({{0, 0}, {4, 4}, {4, 0}, {0, 4}})).find("not a simple polygon"),
            std::string::npos);  // a bow tie
  EXPECT_NE(refusal(outline_room({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{5, 5}, {6, 5}, {6, 6}}}))
                .find("not a simple polygon"),
            std::string::npos);
  EXPECT_NE(refusal(outline_room({{0, 0}, {1, 0}, {2, 0}})).find("room 7"), std::string::npos);
  sgraph::Room outside = outline_room({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}});
  outside.center_given = true;
  outside.center = {3, 3};  // in the notch
  EXPECT_NE(refusal(outside).find("room_center is not inside"), std::string::npos);
}

}  // namespace
}  // namespace snav::map
