#include "snav/semantic/semantic_graph.h"

#include <gtest/gtest.h>

#include "snav/semantic/endpoint.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::semantic {
namespace {

using test::doorway_yaml;
using test::rect_room_yaml;

// A ring of four rooms: 1 (0..4, 0..3), 2 (4.2..8, 0..3), 3 (4.2..8, 3.2..6), 4 (0..4, 3.2..6),
// with doorways 12, 23, 34, 41, and a dead-end room 5 beyond room 3 through doorway 35.
map::GlobalMap ring() {
  const std::string yaml = test::scene_yaml(
      {rect_room_yaml(1, 0, 4, 0, 3, "kitchen"), rect_room_yaml(2, 4.2, 8, 0, 3, "lobby"),
       rect_room_yaml(3, 4.2, 8, 3.2, 6, "office"), rect_room_yaml(4, 0, 4, 3.2, 6, "lab"),
       rect_room_yaml(5, 8.2, 10, 3.2, 6, "store")},
      {doorway_yaml(12, 1, 2, 4.1, 1.5), doorway_yaml(23, 2, 3, 6.0, 3.1),
       doorway_yaml(34, 3, 4, 4.1, 4.5), doorway_yaml(41, 4, 1, 2.0, 3.1),
       doorway_yaml(35, 3, 5, 8.1, 4.5)});
  return map::GlobalMap::build(sgraph::parse_scene(yaml, "ring.yaml").scene);
}

TEST(SemanticGraph, EdgeCostIsCentreToDoorwayPlusPenalty) {
  const map::GlobalMap m = ring();
  SemanticSettings s;
  s.edge_cost = EdgeCost::Euclidean;
  s.doorway_penalty = 0.5;
  const SemanticGraph g(m, s);
  EXPECT_NEAR(g.edge_cost(1, 12), std::hypot(4.1 - 2.0, 0.0) + 0.5, 1e-12);
  s.edge_cost = EdgeCost::Squared;
  const SemanticGraph sq(m, s);
  EXPECT_NEAR(sq.edge_cost(1, 41), 1.6 * 1.6 + 0.5, 1e-12);  // Eq. 1 as written
}

TEST(SemanticGraph, AStarOverRoomCentresFindsTheCheapestRouteAndFR) {
  const map::GlobalMap m = ring();
  SemanticSettings centres;
  centres.edge_cost = EdgeCost::Euclidean;
  const SemanticGraph g(m, centres);
  const Route r = g.search(1, 3);
  ASSERT_TRUE(r.found());
  ASSERT_EQ(r.rooms.size(), 3u);
  EXPECT_EQ(r.rooms.front(), 1);
  EXPECT_EQ(r.rooms.back(), 3);
  EXPECT_EQ(r.doorways.size(), 2u);
  // Both ways round the ring: 1-12-2-23-3 or 1-41-4-34-3; the costs decide.
  const double via2 =
      g.edge_cost(1, 12) + g.edge_cost(2, 12) + g.edge_cost(2, 23) + g.edge_cost(3, 23);
  const double via4 =
      g.edge_cost(1, 41) + g.edge_cost(4, 41) + g.edge_cost(4, 34) + g.edge_cost(3, 34);
  EXPECT_NEAR(r.cost, std::min(via2, via4), 1e-9);
}

TEST(SemanticGraph, BlockedDoorwayReroutesAndNoRouteIsAResult) {
  const map::GlobalMap m = ring();
  SemanticGraph g(m);
  const Route before = g.search(1, 2);
  ASSERT_EQ(before.doorways, std::vector<sgraph::Id>{12});
  g.block_doorway(12);
  const Route after = g.search(1, 2);
  ASSERT_TRUE(after.found());
  EXPECT_EQ(after.doorways, (std::vector<sgraph::Id>{41, 34, 23}));
  g.block_doorway(35);
  const Route none = g.search(1, 5);
  EXPECT_EQ(none.status, RouteStatus::NoRoute);
  g.unblock_doorway(35);
  EXPECT_TRUE(g.search(1, 5).found());
}

TEST(SemanticGraph, ForbiddenRoomIsAvoided) {
  const map::GlobalMap m = ring();
  SemanticGraph g(m);
  g.forbid_room(2);
  const Route r = g.search(1, 3);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.rooms, (std::vector<sgraph::Id>{1, 4, 3}));
  EXPECT_FALSE(g.search(1, 2).found());  // the goal itself is forbidden
  EXPECT_THROW(g.forbid_room(99), std::invalid_argument);
}

TEST(SemanticGraph, SameRoomIsARouteWithoutDoorways) {
  const map::GlobalMap m = ring();
  const Route r = SemanticGraph(m).search(4, 4);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.rooms, std::vector<sgraph::Id>{4});
  EXPECT_TRUE(r.doorways.empty());
}

TEST(SemanticGraph, SceneClosedDoorwayStartsBlocked) {
  std::string yaml = test::two_room_scene();
  yaml.replace(yaml.find("width: 0.9"), 10, "width: 0.9, state: closed");
  const map::GlobalMap m = map::GlobalMap::build(sgraph::parse_scene(yaml, "t.yaml").scene);
  EXPECT_FALSE(SemanticGraph(m).search(1, 2).found());
}

TEST(SemanticGraph, TransitCostsRunDoorwayToDoorwayFromTheQueryPoints) {
  const map::GlobalMap m = ring();
  SemanticSettings s;
  s.edge_cost = EdgeCost::Transit;
  const SemanticGraph g(m, s);
  // From beside doorway 41 in room 1 to beside doorway 34 in room 3: round by room 4.
  const map::Point from(2.0, 2.8), to(4.4, 4.5);
  const Route r = g.search(1, from, 3, to);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.rooms, (std::vector<sgraph::Id>{1, 4, 3}));
  EXPECT_EQ(r.doorways, (std::vector<sgraph::Id>{41, 34}));
  const auto d41 = m.doorway(41)->center, d34 = m.doorway(34)->center;
  const double want = boost::geometry::distance(from, d41) + boost::geometry::distance(d41, d34) +
                      boost::geometry::distance(d34, to);
  EXPECT_NEAR(r.cost, want, 1e-9);
  // From beside doorway 12 the other way round is shorter.
  const Route other = g.search(1, map::Point(3.8, 1.5), 3, map::Point(6.0, 3.5));
  EXPECT_EQ(other.rooms, (std::vector<sgraph::Id>{1, 2, 3}));
  // Blocked doorways and forbidden rooms hold for transit too.
  SemanticGraph cut(m, s);
  cut.block_doorway(41);
  EXPECT_EQ(cut.search(1, from, 3, to).rooms, (std::vector<sgraph::Id>{1, 2, 3}));
  cut.forbid_room(2);
  EXPECT_FALSE(cut.search(1, from, 3, to).found());
}

TEST(Endpoint, PointsIdsAndNames) {
  const map::GlobalMap m = ring();
  EXPECT_EQ(resolve_endpoint("1.0, 2.0", m).room, 1);
  EXPECT_EQ(resolve_endpoint("3", m).room, 3);
  EXPECT_EQ(resolve_endpoint("office", m).room, 3);
  const Endpoint named = resolve_endpoint("lab", m);
  EXPECT_NEAR(named.point.x(), 2.0, 1e-12);
  EXPECT_NEAR(named.point.y(), 4.6, 1e-12);
  EXPECT_THROW(resolve_endpoint("-5,-5", m), std::invalid_argument);
  EXPECT_THROW(resolve_endpoint("garage", m), std::invalid_argument);
  EXPECT_THROW(resolve_endpoint("42", m), std::invalid_argument);
  try {
    resolve_endpoint("4.1,1.5", m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("doorway 12"), std::string::npos) << e.what();
  }
}


// An L-shaped room (0..8 x 0..4 and 0..4 x 4..8) with a column, and a room beside its foot.
map::GlobalMap ell() {
  const std::string yaml = R"(rooms:
  - id: 1
    contour: [[0, 0], [8, 0], [8, 4], [4, 4], [4, 8], [0, 8]]
    holes: [[[1.8, 1.8], [2.2, 1.8], [2.2, 2.2], [1.8, 2.2]]]
  - id: 2
    contour: [[4.2, 4.2], [8, 4.2], [8, 8], [4.2, 8]]
doorways:
  - {id: 12, room1_id: 1, room2_id: 2, door_pos_w: {x: 4.1, y: 6.5, z: 0}, width: 0.9}
  - {id: 21, room1_id: 2, room2_id: 1, door_pos_w: {x: 6.5, y: 4.1, z: 0}, width: 0.9}
)";
  return map::GlobalMap::build(sgraph::parse_scene(yaml, "ell.yaml").scene);
}

TEST(SemanticGraph, CrossingAnLShapedRoomCostsTheWayRoundItsInnerCorner) {
  const map::GlobalMap m = ell();
  const SemanticGraph g(m);
  // Both ends in the L; the straight line cuts through the notch, so the way turns at (4, 4).
  const Route r = g.search(1, map::Point(2, 7), 1, map::Point(7, 2));
  ASSERT_TRUE(r.found());
  const double around = 2 * std::hypot(2.0, 3.0);
  // Through room 2 instead: in at doorway 12, out at 21; longer than round the corner here.
  EXPECT_EQ(r.rooms, std::vector<sgraph::Id>({1}));
  EXPECT_NEAR(r.cost, around, 1e-9);
  // Seen from (3.9, 7.9) to (7.9, 3.9), the corner costs more than the short cut through
  // room 2's two doorways.
  const Route via = g.search(1, map::Point(3.9, 7.5), 1, map::Point(7.5, 3.9));
  ASSERT_TRUE(via.found());
  const double corner = 2 * std::hypot(0.1, 3.5);
  EXPECT_LT(via.cost, corner);
  EXPECT_EQ(via.rooms, std::vector<sgraph::Id>({1, 2, 1}));
}

TEST(SemanticGraph, AConvexRoomKeepsTheStraightLine) {
  const map::GlobalMap m = ring();
  const SemanticGraph g(m);
  const Route r = g.search(1, map::Point(0.5, 0.5), 1, map::Point(3.5, 2.5));
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.rooms, std::vector<sgraph::Id>({1}));
  EXPECT_NEAR(r.cost, std::hypot(3.0, 2.0), 1e-12);
}
}  // namespace
}  // namespace snav::semantic
