// The shortest path inside one room against two yardsticks: the exact optimum (Polyanya on a
// CGAL mesh of the free space) of the room alone, for a disc of 1 mm, and the room's other
// method, the visibility graph of its reflex corners. (At a radius of 1e-7 m the optimum's
// shrunk corners are arcs of points 1e-8 m apart, and it missed a way round a column's
// corner: a yardstick is only as good as the radii it is used at.)
#include "semantic/room_geodesic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>

#include "snav/geometric/exact_optimum.h"

namespace snav::semantic {
namespace {

namespace bg = boost::geometry;

// An L of 12 x 10 m with a jagged south wall (as a traced map draws it) and two columns.
map::RoomContour jagged_room() {
  map::RoomContour c;
  c.id = 1;
  std::vector<map::Point> outer;
  for (int k = 0; k <= 24; ++k) outer.emplace_back(0.5 * k, (k % 2) ? 0.06 : 0.0);
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{12, 4}, {5, 4}, {5, 10}, {0, 10}})
    outer.emplace_back(x, y);
  for (const map::Point& p : outer) c.polygon.outer().push_back(p);
  c.polygon.outer().push_back(outer.front());
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{2, 2}, {7, 1.5}}) {
    c.polygon.inners().emplace_back();
    auto& h = c.polygon.inners().back();
    for (const auto& [u, v] :
         std::vector<std::pair<double, double>>{{0, 0}, {0.6, 0}, {0.6, 0.8}, {0, 0.8}, {0, 0}})
      h.emplace_back(x + u, y + v);
  }
  bg::correct(c.polygon);
  c.convex = false;
  return c;
}

TEST(RoomGeodesic, EqualsTheExactOptimumInsideAJaggedLWithColumns) {
  const map::RoomContour room = jagged_room();
  ASSERT_TRUE(bg::is_valid(room.polygon));
  const RoomGeodesic g(room), graph(room, RoomGeodesic::Method::VisibilityGraph);
  ASSERT_EQ(g.method(), RoomGeodesic::Method::Mesh);
  constexpr double kRadius = 1e-3;
  const geometric::ExactOptimum opt(map::MultiPolygon{room.polygon}, kRadius);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0, 12), y(0, 10);
  int checked = 0;
  while (checked < 300) {
    // Drawn in sequence: the order of a call's arguments is the compiler's choice.
    const double ax = x(rng), ay = y(rng), bx = x(rng), by = y(rng);
    const map::Point a(ax, ay), b(bx, by);
    if (!bg::within(a, room.polygon) || !bg::within(b, room.polygon)) continue;
    std::vector<map::Point> path;
    const auto best = opt.shortest(a, b, &path);
    if (!best) continue;  // a point within 1 mm of a wall
    // A point path is never longer than a disc's; the disc's detour round each corner it
    // turns at is about a millimetre: 2 mm allowed (the defect above was 48 mm).
    const double d = g.distance(a, b);
    EXPECT_LE(d, *best + 1e-9);
    EXPECT_NEAR(d, *best, 2e-3) << "(" << a.x() << ", " << a.y() << ") -> (" << b.x() << ", "
                                << b.y() << ")" <<
        [&] {
          std::string s;
          for (const map::Point& p : path)
            s += " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
          return s;
        }();
    EXPECT_NEAR(graph.distance(a, b), d, 1e-9);
    ++checked;
  }
}

// A 20 x 20 m room whose south wall is a sawtooth of `teeth` corners 1 cm high, as
// benchmarks/load_inputs.py draws it.
map::RoomContour sawtooth_room(int teeth) {
  map::RoomContour c;
  c.id = 1;
  auto& outer = c.polygon.outer();
  outer.emplace_back(0, 0);
  for (int i = 1; i <= teeth; ++i)  // written with 6 decimals
    outer.emplace_back(std::round(2e7 * i / (teeth + 1)) / 1e6, (i % 2) ? 0.01 : 0.0);
  outer.emplace_back(20, 20);
  outer.emplace_back(0, 20);
  outer.push_back(outer.front());
  bg::correct(c.polygon);
  c.convex = false;
  return c;
}

map::RoomContour room_of(const std::vector<map::Point>& outer,
                         const std::vector<std::vector<map::Point>>& holes = {}) {
  map::RoomContour c;
  c.id = 1;
  c.polygon.outer().assign(outer.begin(), outer.end());
  c.polygon.outer().push_back(outer.front());
  for (const auto& h : holes) {
    c.polygon.inners().emplace_back(h.begin(), h.end());
    c.polygon.inners().back().push_back(h.front());
  }
  bg::correct(c.polygon);
  c.convex = false;
  return c;
}

std::vector<map::Point> square(double x, double y, double side) {
  return {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
}

// A room as a traced map draws it: an L whose walls zigzag (random steps across each wall,
// some of them on a line, some teeth square), with a few columns (turned squares).
map::RoomContour random_room(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<map::Point> l = {{0, 0}, {12, 0}, {12, 4}, {5, 4}, {5, 10}, {0, 10}};
  map::Polygon outline;
  for (std::size_t k = 0; k < l.size(); ++k) {
    const map::Point &a = l[k], &b = l[(k + 1) % l.size()];
    const int pieces = 1 + static_cast<int>(u(rng) * 40);
    const double nx = -(b.y() - a.y()), ny = b.x() - a.x(), n = std::hypot(nx, ny);
    const bool square_teeth = u(rng) < 0.3;
    for (int i = 0; i < pieces; ++i) {
      const double t = static_cast<double>(i) / pieces, t2 = (i + 0.5) / pieces;
      const double off =
          square_teeth ? ((i % 2) ? 0.05 : 0.0) : (u(rng) < 0.3 ? 0.0 : 0.1 * u(rng) - 0.05);
      auto at = [&](double s, double o) {
        return map::Point(a.x() + s * (b.x() - a.x()) + o * nx / n,
                          a.y() + s * (b.y() - a.y()) + o * ny / n);
      };
      outline.outer().push_back(at(t, i == 0 ? 0.0 : off));
      if (square_teeth) outline.outer().push_back(at(t2, off));
    }
  }
  outline.outer().push_back(outline.outer().front());
  bg::correct(outline);
  map::RoomContour c;
  c.id = 1;
  c.polygon = outline;
  const int columns = static_cast<int>(u(rng) * 4);
  for (int tries = 0; tries < 50 && static_cast<int>(c.polygon.inners().size()) < columns;
       ++tries) {
    const double cx = 0.5 + 11 * u(rng), cy = 0.5 + 9 * u(rng), r = 0.2 + 0.4 * u(rng), th = u(rng);
    map::Polygon column;
    for (int k = 0; k < 4; ++k)
      column.outer().emplace_back(cx + r * std::cos(th + k * M_PI / 2),
                                  cy + r * std::sin(th + k * M_PI / 2));
    column.outer().push_back(column.outer().front());
    bg::correct(column);
    // 5 cm apart from the walls and the other columns: its square 5 cm larger.
    map::Polygon grown;
    for (int k = 0; k < 4; ++k)
      grown.outer().emplace_back(cx + (r + 0.08) * std::cos(th + k * M_PI / 2),
                                 cy + (r + 0.08) * std::sin(th + k * M_PI / 2));
    grown.outer().push_back(grown.outer().front());
    bg::correct(grown);
    if (!bg::within(grown, outline)) continue;
    bool apart = true;
    for (const auto& h : c.polygon.inners()) {
      map::Polygon other;
      other.outer().assign(h.begin(), h.end());
      bg::correct(other);
      apart = apart && bg::disjoint(grown, other);
    }
    if (apart) c.polygon.inners().emplace_back(column.outer().rbegin(), column.outer().rend());
  }
  bg::correct(c.polygon);
  c.convex = false;
  return c;
}

// Both methods between `pairs` pairs of points: inside, outside (taken to the room first),
// and on its corners. Two exact methods, one answer: the same path summed the same way, equal
// but for paths of equal length a hair apart (a tolerance of 1e-9 m). Returns the pairs equal
// to the bit.
int expect_methods_agree(const map::RoomContour& room, std::mt19937& rng, int pairs,
                         const std::string& what) {
  std::string why;
  EXPECT_TRUE(bg::is_valid(room.polygon, why)) << what << ": " << why;
  const RoomGeodesic mesh(room), graph(room, RoomGeodesic::Method::VisibilityGraph);
  EXPECT_EQ(mesh.method(), RoomGeodesic::Method::Mesh) << what;
  EXPECT_EQ(graph.method(), RoomGeodesic::Method::VisibilityGraph);
  std::vector<map::Point> corners(room.polygon.outer().begin(), room.polygon.outer().end());
  for (const auto& h : room.polygon.inners()) corners.insert(corners.end(), h.begin(), h.end());
  map::Box box;
  bg::envelope(room.polygon, box);
  std::uniform_real_distribution<double> x(box.min_corner().x() - 0.2, box.max_corner().x() + 0.2),
      y(box.min_corner().y() - 0.2, box.max_corner().y() + 0.2), u(0, 1);
  auto draw = [&] {
    if (u(rng) < 0.15)
      return corners[static_cast<std::size_t>(u(rng) * corners.size()) % corners.size()];
    const double px = x(rng), py = y(rng);
    return map::Point(px, py);
  };
  int equal = 0;
  for (int q = 0; q < pairs; ++q) {
    const map::Point a = draw(), b = draw();
    const double dm = mesh.distance(a, b), dg = graph.distance(a, b);
    EXPECT_NEAR(dm, dg, 1e-9) << what << std::setprecision(17) << ": (" << a.x() << ", " << a.y()
                              << ") -> (" << b.x() << ", " << b.y() << ")";
    equal += dm == dg;
  }
  return equal;
}

TEST(RoomGeodesic, TheMeshAgreesWithTheVisibilityGraphInGeneratedRooms) {
  std::mt19937 rng(11);
  int equal = 0;
  for (int r = 0; r < 40; ++r)
    equal += expect_methods_agree(random_room(rng), rng, 60, "room " + std::to_string(r));
  std::cout << "40 rooms, 2400 pairs, " << equal << " equal to the bit\n";
}

TEST(RoomGeodesic, TheMeshAgreesWithTheVisibilityGraphRoundColumnsCombsAndSpirals) {
  // Where the mesh once went wrong: holes joined along a column's side (a grid of columns,
  // columns level with the outline's corners), a point a hair off a corner (a spiral's walls
  // seen from outside), deep teeth.
  std::mt19937 rng(5);
  std::vector<std::vector<map::Point>> grid;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j) grid.push_back(square(2 + 3.5 * i, 2 + 3 * j, 0.5));
  expect_methods_agree(room_of({{0, 0}, {20, 0}, {20, 10}, {0, 10}}, grid), rng, 300,
                       "column grid");
  expect_methods_agree(
      room_of({{0, 0}, {12, 0}, {12, 3}, {10, 3}, {10, 7}, {0, 7}},
              {square(2, 2, 1), square(2, 4, 1), square(5, 2, 1), square(8, 3, 1)}),
      rng, 300, "columns level with an L's corners");
  std::vector<map::Point> comb;
  for (int i = 0; i < 30; ++i)
    for (const auto& [dx, y] :
         std::vector<std::pair<double, double>>{{0, 0}, {0, -3}, {0.5, -3}, {0.5, 0}})
      comb.emplace_back(i + dx, y);
  for (const auto& [cx, cy] : std::vector<std::pair<double, double>>{{30, 0}, {30, 5}, {0, 5}})
    comb.emplace_back(cx, cy);
  expect_methods_agree(room_of(comb, {square(5, 2, 1), square(15, 2, 1)}), rng, 300, "comb");
  std::vector<map::Point> spiral, inner;
  for (int k = 0; k < 40; ++k) {
    const double a = k * 0.4, r = 1 + 0.35 * a;
    spiral.emplace_back((r + 1) * std::cos(a), (r + 1) * std::sin(a));
    inner.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  spiral.insert(spiral.end(), inner.rbegin(), inner.rend());
  expect_methods_agree(room_of(spiral), rng, 300, "spiral");
  // Taken to the wall, this start lies 5e-16 m off a corner, outside the boxes of some of
  // the triangles round it: one of those is the way out.
  const map::Point a(-3.7115594163549912, -5.6348125471832358),
      b(1.9180487157476689, -3.3648578821975348);
  EXPECT_NEAR(RoomGeodesic(room_of(spiral)).distance(a, b),
              RoomGeodesic(room_of(spiral), RoomGeodesic::Method::VisibilityGraph).distance(a, b),
              1e-9);
  expect_methods_agree(sawtooth_room(60), rng, 300, "sawtooth");
}

TEST(RoomGeodesic, RingsThatTouchKeepTheVisibilityGraph) {
  // A column touching the south wall at a point leaves a way through that point.
  const RoomGeodesic g(room_of({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{5, 0}, {6, 1}, {4, 1}}}));
  EXPECT_EQ(g.method(), RoomGeodesic::Method::VisibilityGraph);
  EXPECT_NEAR(g.distance(map::Point(4, 0.2), map::Point(6, 0.2)), 2 * std::hypot(1, 0.2), 1e-12);
}

TEST(RoomGeodesic, APathAlongASlantedWallIsSeen) {
  // The doorway's centre beyond the sawtooth room's east wall (slanted: from (19.92, 0) to
  // (20, 20)) is taken to the wall; from there to the wall's end the path runs along it. The
  // visibility graph took a midpoint of that piece a hair outside for a wall in the way and
  // went round: 30.12 m, not 10.14 m.
  const map::RoomContour room = sawtooth_room(250);
  const map::Point door(20.1, 10), corner(20, 20);
  const map::Point foot = map::closest_on_segment(door, map::Point(19.920319, 0), corner);
  const double along = std::hypot(door.x() - foot.x(), door.y() - foot.y()) +
                       std::hypot(corner.x() - foot.x(), corner.y() - foot.y());
  for (const auto method : {RoomGeodesic::Method::Mesh, RoomGeodesic::Method::VisibilityGraph})
    EXPECT_NEAR(RoomGeodesic(room, method).distance(door, corner), along, 1e-9);
}

TEST(RoomGeodesic, WorkGrowsLinearlyWithTheCorners) {
  // Building the room and crossing it: the centre to the doorway's wall, from a tooth's gap
  // to another along the teeth, and along the tips. 2x, 4x, 8x the corners: at most twice as
  // many steps per corner as at 1x. (The visibility graph took 8x the steps for 2x.)
  std::size_t first = 0;
  for (int scale : {1, 2, 4, 8}) {
    const RoomGeodesic g(sawtooth_room(250 * scale));
    ASSERT_EQ(g.method(), RoomGeodesic::Method::Mesh);
    g.distance(map::Point(10, 10), map::Point(20.1, 10));
    g.distance(map::Point(1.005, 0.004), map::Point(18.995, 0.004));
    g.distance(map::Point(3, 0.02), map::Point(17, 0.02));
    if (scale == 1) first = g.steps();
    std::cout << 250 * scale << " teeth: " << g.steps() << " steps\n";
    ASSERT_LE(g.steps(), 2 * scale * first) << scale << "x the corners";
  }
}

TEST(RoomGeodesic, APointOutsideIsTakenToTheRoomFirst) {
  const RoomGeodesic g(jagged_room());
  // 0.1 m beyond the west wall, then straight on inside.
  EXPECT_NEAR(g.distance(map::Point(-0.1, 8), map::Point(2, 8)), 2.1, 1e-9);
}

}  // namespace
}  // namespace snav::semantic
