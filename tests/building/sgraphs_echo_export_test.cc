#include "snav/building/sgraphs_echo_export.h"

#include <gtest/gtest.h>

#include "bim_plan_generator.h"
#include "snav/building/wall_plan_import.h"
#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::building {
namespace {

std::vector<sgraph::Vec2> turned(const std::vector<sgraph::Vec2>& pts, double deg) {
  const double a = deg * M_PI / 180, c = std::cos(a), s = std::sin(a);
  std::vector<sgraph::Vec2> out;
  for (const sgraph::Vec2& p : pts) out.push_back({c * p.x - s * p.y, s * p.x + c * p.y});
  return out;
}

sgraph::Room contour_room(sgraph::Id id, std::vector<sgraph::Vec2> contour) {
  sgraph::Room r;
  r.id = id;
  r.contour = std::move(contour);
  r.center_given = false;
  return r;
}

// Writes the export beside the test, loads it back as `snav map ROOMS --doorways D` would.
sgraph::Scene round_trip(const SgraphsEcho& e, const std::string& stem) {
  const std::string rooms = test::write_temp(stem + "_rooms_echo.yaml", e.rooms_yaml);
  const std::string doors = test::write_temp(stem + "_doorways.yaml", e.doorways_yaml);
  const sgraph::LoadedScene loaded = sgraph::load_scene(rooms, doors);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  return loaded.scene;
}

void expect_same_map(const sgraph::Scene& a, const sgraph::Scene& b) {
  const map::GlobalMap ma = map::GlobalMap::build(a);
  map::GlobalMap mb;
  ASSERT_NO_THROW(mb = map::GlobalMap::build(b));
  ASSERT_EQ(ma.rooms().size(), mb.rooms().size());
  for (const map::RoomContour& r : ma.rooms()) {
    ASSERT_NE(mb.room(r.id), nullptr) << "room " << r.id;
    EXPECT_NEAR(mb.room(r.id)->area, r.area, 1e-6 * r.area) << "room " << r.id;
  }
  ASSERT_EQ(a.doorways.size(), b.doorways.size());
  for (const sgraph::Doorway& d : a.doorways) {
    const sgraph::Doorway* e = b.find_doorway(d.id);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(std::minmax(d.room1_id, d.room2_id), std::minmax(e->room1_id, e->room2_id));
    EXPECT_DOUBLE_EQ(e->pos.x, d.pos.x);
    EXPECT_DOUBLE_EQ(e->width, d.width);
  }
  EXPECT_NEAR(ma.free_area(), mb.free_area(), 1e-6 * ma.free_area());
}

TEST(SgraphsEchoExport, RectanglesOfAnyTurnBecomeTheirFourPlanesAndLoadBack) {
  sgraph::Scene s;
  s.rooms.push_back(contour_room(1, turned({{0, 0}, {4, 0}, {4, 3}, {0, 3}}, 17)));
  s.rooms.push_back(contour_room(2, turned({{4.1, 0}, {4.1, 3}, {7, 3}, {7, 1.5}, {7, 0}}, 17)));
  // Room 2 lists a corner on a side; room 3 is turned 45 degrees: |nx| = |ny|, a tie the
  // export must still split into two x-planes and two y-planes.
  s.rooms.push_back(contour_room(3, turned({{-5, -5}, {-2, -5}, {-2, -2}, {-5, -2}}, 45)));
  const auto d = turned({{4.05, 1.5}}, 17)[0];
  s.doorways.push_back({10, 1, 2, d, 0.9, sgraph::DoorState::Open, {}});
  s.rooms[0].neighbour_ids = {2};
  const SgraphsEcho e = export_sgraphs_echo(s);
  EXPECT_TRUE(e.notes.empty()) << e.notes.front();
  EXPECT_NE(e.rooms_yaml.find("x_planes:\n      - {id: 1, nx: "), std::string::npos)
      << e.rooms_yaml;
  EXPECT_NE(e.rooms_yaml.find("neighbour_ids: [2]"), std::string::npos);
  EXPECT_NE(e.rooms_yaml.find("data_source: 'bim'"), std::string::npos);
  const sgraph::Scene back = round_trip(e, "rects");
  for (const sgraph::Room& r : back.rooms) {
    EXPECT_EQ(r.x_planes.size(), 2u);
    EXPECT_EQ(r.y_planes.size(), 2u);
    for (const sgraph::Plane& p : r.x_planes) EXPECT_GE(std::abs(p.nx), std::abs(p.ny) - 1e-12);
    for (const sgraph::Plane& p : r.x_planes) EXPECT_LE(p.d, 0);
  }
  expect_same_map(s, back);
}

TEST(SgraphsEchoExport, AnImportedPlanOfRectanglesRoundTrips) {
  testing::Plan plan;
  const double t = 0.15;
  plan.walls = {{{0, 0}, {8, 0}, t},
                {{8, 0}, {8, 4}, t},
                {{0, 4}, {8, 4}, t},
                {{0, 0}, {0, 4}, t},
                {{4, 0}, {4, 4}, t}};
  plan.doors = {{4, 2.0, 0.9, 50, 1, 2, 1, 2}};
  plan.rotate_deg = 17;
  const std::vector<Element> els = parse_wall_plan(testing::bim_json(plan), "two.json");
  const ImportResult r = import_wall_plan(els);
  ASSERT_EQ(r.scene.rooms.size(), 2u) << import_summary(r);
  const SgraphsEcho e = export_sgraphs_echo(r.scene);
  EXPECT_TRUE(e.notes.empty()) << e.notes.front();
  expect_same_map(r.scene, round_trip(e, "imported"));
}

TEST(SgraphsEchoExport, OtherShapesGetTheirBoundingRectangleAndANote) {
  sgraph::Scene s;
  s.rooms.push_back(contour_room(7, {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}));
  const SgraphsEcho e = export_sgraphs_echo(s);
  ASSERT_EQ(e.notes.size(), 1u);
  EXPECT_NE(e.notes[0].find("room 7 is not a rectangle (12.00 m^2 against its bounding "
                            "rectangle's 16.00 m^2)"),
            std::string::npos)
      << e.notes[0];
  EXPECT_NE(e.notes[0].find("may not load cleanly"), std::string::npos);
  const sgraph::Scene back = round_trip(e, "l_shape");
  EXPECT_NEAR(map::GlobalMap::build(back).room(7)->area, 16.0, 1e-9);
}

TEST(SgraphsEchoExport, RoomsOfPlanesKeepTheirPlanes) {
  const sgraph::Scene s = sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml").scene;
  const SgraphsEcho e = export_sgraphs_echo(s);
  EXPECT_FALSE(e.notes.empty());  // the paper's rooms are named; RoomsData has no names
  expect_same_map(s, round_trip(e, "paper"));
}

}  // namespace
}  // namespace snav::building
