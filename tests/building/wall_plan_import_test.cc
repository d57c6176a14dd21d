#include "snav/building/wall_plan_import.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "bim_plan_generator.h"
#include "building/door_room_ids.h"
#include "snav/building/building_import.h"
#include "snav/building/wall_openings.h"
#include "snav/building/wall_pairing.h"
#include "snav/map/global_map.h"
#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

using sgraph::Id;
using testing::Plan;

map::Polygon outline(const sgraph::Room& r) {
  map::Polygon p;
  for (const sgraph::Vec2& v : r.contour) p.outer().emplace_back(v.x, v.y);
  p.outer().push_back(p.outer().front());
  for (const auto& h : r.holes) {
    p.inners().emplace_back();
    for (const sgraph::Vec2& v : h) p.inners().back().emplace_back(v.x, v.y);
    p.inners().back().push_back(p.inners().back().front());
  }
  map::bg::correct(p);
  return p;
}

struct Expect {
  std::set<Id> rooms{1, 2, 3, 4};                 // truth rooms recovered
  std::set<long long> doors{101, 102, 103, 104};  // doorways found
  bool ids_kept = true;
};

// Checks the import against the plan's truth; returns truth id -> imported id.
std::map<Id, Id> check(const ImportResult& r, const Plan& plan, const Expect& ex) {
  std::map<Id, Id> id_of;
  EXPECT_EQ(r.scene.rooms.size(), ex.rooms.size()) << import_summary(r);
  for (const testing::TruthRoom& t : plan.rooms) {
    if (!ex.rooms.count(t.id)) continue;
    // The imported room that covers most of the true one.
    const map::Polygon truth_poly = testing::truth_interior(plan, t);
    const sgraph::Room* found = nullptr;
    double most = 0.5 * map::bg::area(truth_poly);
    for (const sgraph::Room& room : r.scene.rooms) {
      map::MultiPolygon common;
      map::bg::intersection(truth_poly, outline(room), common);
      if (map::bg::area(common) > most) {
        most = map::bg::area(common);
        found = &room;
      }
    }
    if (!found) {
      ADD_FAILURE() << "truth room " << t.id << " not recovered\n" << import_summary(r);
      continue;
    }
    const double area = map::bg::area(outline(*found)), truth = testing::truth_area(plan, t);
    EXPECT_NEAR(area, truth, 0.03 * truth) << "truth room " << t.id;
    EXPECT_FALSE(found->center_given);
    if (ex.ids_kept) {
      EXPECT_EQ(found->id, t.id);
    }
    id_of[t.id] = found->id;
  }
  EXPECT_EQ(r.scene.doorways.size(), ex.doors.size()) << import_summary(r);
  for (const testing::DoorSpec& d : plan.doors) {
    if (!ex.doors.count(d.tag)) continue;
    const sgraph::Doorway* dw = r.scene.find_doorway(d.tag);
    if (!dw) {
      ADD_FAILURE() << "door " << d.tag << " not found\n" << import_summary(r);
      continue;
    }
    const map::Point truth = testing::door_center(plan, d);
    EXPECT_LT(std::hypot(dw->pos.x - truth.x(), dw->pos.y - truth.y()), 0.12) << "door " << d.tag;
    EXPECT_NEAR(dw->width, d.width, 0.1 * d.width) << "door " << d.tag;
    EXPECT_EQ(std::minmax(dw->room1_id, dw->room2_id), std::minmax(id_of[d.g1], id_of[d.g2]))
        << "door " << d.tag;
  }
  EXPECT_NO_THROW(map::GlobalMap::build(r.scene)) << import_summary(r);
  return id_of;
}

ImportResult import_json(const std::string& text, const WallPlanSettings& st = {}) {
  return import_wall_plan(parse_wall_plan(text, "plan.json"), st, SourceKind::BimJson, "plan.json");
}

bool has_note(const ImportResult& r, const std::string& part) {
  for (const std::string& n : r.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

bool dropped_door(const ImportResult& r, long long tag, const std::string& why) {
  for (const DroppedDoor& d : r.dropped_doors)
    if (d.element == "door TAG " + std::to_string(tag) && d.why.find(why) != std::string::npos)
      return true;
  return false;
}

bool dropped(const ImportResult& r, DroppedRegion::Why why) {
  for (const DroppedRegion& d : r.dropped)
    if (d.why == why) return true;
  return false;
}

Plan noisy(Plan p) {
  p.rotate_deg = 17;
  p.shift = map::Point(3, -2);
  p.jitter = 0.003;
  p.door_inset = 0.03;
  p.door_skin = 0.03;
  return p;
}

TEST(WallPlanImport, RecoversEveryRoomAndDoorwayOfTheBasePlan) {
  const Plan plan = testing::base_plan();
  const ImportResult r = import_json(testing::bim_json(plan));
  check(r, plan, {});
  EXPECT_TRUE(dropped_door(r, 105, "outside")) << import_summary(r);
  EXPECT_FALSE(has_note(r, "names rooms")) << import_summary(r);
  EXPECT_EQ(r.scene.rooms[2].neighbour_ids, (std::vector<Id>{1, 2, 4}));
}

TEST(WallPlanImport, RotatedJitteredWithWallLeftInTheDoors) {
  const Plan plan = noisy(testing::base_plan(0.2));
  check(import_json(testing::bim_json(plan)), plan, {});
}

TEST(WallPlanImport, ASlantedOuterWall) {
  Plan plan = testing::base_plan(0.15, 0.0568);
  plan.jitter = 0.002;
  check(import_json(testing::bim_json(plan)), plan, {});
}

TEST(WallPlanImport, TheCompanionsFacesGiveTheSameRooms) {
  const Plan plan = noisy(testing::base_plan(0.12));
  const ImportResult r = import_json(testing::bim_faces_json(plan));
  check(r, plan, {});
  EXPECT_TRUE(has_note(r, "faces paired into walls, 0 without")) << import_summary(r);
}

TEST(WallPlanImport, TheIsGraphsCsvGivesTheRoomsWithoutDoorways) {
  Plan plan = testing::base_plan(0.15);
  plan.rotate_deg = -8;
  plan.jitter = 0.002;
  const std::vector<Element> els = parse_wall_plan(testing::is_graphs_csv(plan), "walls.csv");
  const ImportResult r = import_wall_plan(els, {}, SourceKind::IsGraphsCsv, "walls.csv");
  Expect ex;
  ex.doors = {};
  ex.ids_kept = false;
  check(r, plan, ex);
  EXPECT_TRUE(has_note(r, "no doors")) << import_summary(r);
}

// The CSV has no doors; where its walls stop either side of an opening, the gap is the door.
TEST(WallPlanImport, AnIsGraphsCsvCutAtItsDoorsGetsADoorwayInEachGap) {
  Plan plan = testing::base_plan(0.15);
  plan.rotate_deg = 23;
  plan.jitter = 0.002;
  const PairedWalls walls =
      pair_faces(parse_wall_plan(testing::is_graphs_csv(plan, true), "walls.csv"));
  const std::vector<Element> gaps = doors_in_gaps(walls.walls);
  EXPECT_EQ(gaps.size(), plan.doors.size());  // 105, in the outer wall, too
  std::vector<Element> all = walls.walls;
  all.insert(all.end(), gaps.begin(), gaps.end());
  const ImportResult r = import_wall_plan(all, {}, SourceKind::IsGraphsCsv, "walls.csv");
  EXPECT_EQ(r.scene.rooms.size(), 4u) << import_summary(r);
  ASSERT_EQ(r.scene.doorways.size(), 4u) << import_summary(r);
  EXPECT_FALSE(has_note(r, "names rooms")) << import_summary(r);  // the gaps name none
  for (const testing::DoorSpec& d : plan.doors) {
    if (d.g1 == 0) continue;  // 105 leads outside
    const map::Point truth = testing::door_center(plan, d);
    const sgraph::Doorway* near = nullptr;
    for (const sgraph::Doorway& dw : r.scene.doorways)
      if (std::hypot(dw.pos.x - truth.x(), dw.pos.y - truth.y()) < 0.12) near = &dw;
    ASSERT_TRUE(near) << "door " << d.tag << "\n" << import_summary(r);
    EXPECT_NEAR(near->width, d.width, 0.1 * d.width) << "door " << d.tag;
  }
  EXPECT_NO_THROW(map::GlobalMap::build(r.scene));
  // Walls that run through their doors leave no gap: no door is invented.
  EXPECT_TRUE(
      doors_in_gaps(pair_faces(parse_wall_plan(testing::is_graphs_csv(plan), "w.csv")).walls)
          .empty());
}

// Faces given their wall's thickness are each a box of the whole wall: every wall twice. An
// opening is still one doorway (it was found between each pair of the four pieces).
TEST(WallPlanImport, AnIsGraphsCsvWhoseFacesHaveAThicknessFindsEachOpeningOnce) {
  const Plan plan = testing::base_plan(0.2);
  std::string csv = testing::is_graphs_csv(plan, true);
  for (std::size_t at = csv.find(",0\n"); at != std::string::npos; at = csv.find(",0\n", at + 1))
    csv.replace(at, 3, ",0.2\n");
  const PairedWalls walls = pair_faces(parse_wall_plan(csv, "walls.csv"));
  EXPECT_EQ(walls.paired + walls.unpaired, 0);  // no bare face: each row is a box
  const std::vector<Element> gaps = doors_in_gaps(walls.walls);
  EXPECT_EQ(gaps.size(), plan.doors.size());
  std::vector<Element> all = walls.walls;
  all.insert(all.end(), gaps.begin(), gaps.end());
  const ImportResult r = import_wall_plan(all, {}, SourceKind::IsGraphsCsv, "walls.csv");
  EXPECT_EQ(r.scene.rooms.size(), 4u) << import_summary(r);
  EXPECT_EQ(r.scene.doorways.size(), 4u) << import_summary(r);
}

TEST(WallOpenings, OnlyGapsOfADoorsWidthInOneWallAreDoors) {
  // Pieces of one wall over y in [0, 0.2], each from its left end (normal (0, 1), so its
  // tangent is (1, 0)): gaps of 0.3 m (a joint), 0.9 m (a door) and 3 m (open).
  auto piece = [](double x0, double x1, long long tag) {
    Element e;
    e.tag = tag;
    e.corner = map::Point(x0, 0.2);
    e.normal = map::Point(0, 1);
    e.length = x1 - x0;
    e.thickness = 0.2;
    return e;
  };
  const std::vector<Element> pieces = {piece(0, 2, 1), piece(2.3, 4, 2), piece(4.9, 6, 3),
                                       piece(9, 10, 4)};
  const std::vector<Element> doors = doors_in_gaps(pieces);
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_NEAR(element_center(doors[0]).x(), 4.45, 1e-9);
  EXPECT_NEAR(doors[0].length, 0.9, 1e-9);
  EXPECT_EQ(doors[0].r1, 0);
  // A wall across the gap (a T-junction) fills it.
  Element across;
  across.tag = 9;
  across.corner = map::Point(4.3, -3);
  across.normal = map::Point(-1, 0);  // tangent (0, 1): up from the corner
  across.length = 6;
  across.thickness = -0.4;  // the box reaches +x, over the gap
  std::vector<Element> with = pieces;
  with.push_back(across);
  EXPECT_TRUE(doors_in_gaps(with).empty());
  OpeningSettings bad;
  bad.max_width = 0.1;
  EXPECT_THROW(doors_in_gaps(pieces, bad), std::invalid_argument);
}

TEST(WallPlanImport, ADoubleWallsSliverIsDroppedAndItsDoorBridgesIt) {
  Plan plan = noisy(testing::base_plan(0.1));
  plan.walls[5].gap = 0.05;
  const double off = 0.025 + 0.05;  // centre line of each of the two walls
  plan.rooms[0].centreline = {{0, 0}, {4 - off, 0}, {4 - off, 4}, {0, 4}};
  plan.rooms[1].centreline = {{4 + off, 0}, {10, 0}, {10, 4}, {4 + off, 4}};
  const ImportResult r = import_json(testing::bim_json(plan));
  check(r, plan, {});
  EXPECT_TRUE(dropped(r, DroppedRegion::Why::Sliver)) << import_summary(r);
}

TEST(WallPlanImport, ARoomOpenToTheOutsideIsReportedNotUsed) {
  Plan plan = testing::base_plan();
  plan.walls[2].q = map::Point(8, 8);  // the north wall leaves a gap over room 4
  plan.walls.push_back({{9.2, 8}, {10, 8}, 0.15});
  plan.jitter = 0.002;
  const ImportResult r = import_json(testing::bim_json(plan));
  Expect ex;
  ex.rooms = {1, 2, 3};
  ex.doors = {101, 102, 103};
  check(r, plan, ex);
  EXPECT_TRUE(dropped(r, DroppedRegion::Why::OpenToOutside)) << import_summary(r);
  EXPECT_TRUE(dropped_door(r, 104, "open to the outside")) << import_summary(r);

  WallPlanSettings keep;
  keep.keep_open = true;
  const ImportResult k = import_json(testing::bim_json(plan), keep);
  EXPECT_EQ(k.scene.rooms.size(), 4u) << import_summary(k);
  EXPECT_EQ(k.scene.doorways.size(), 4u) << import_summary(k);
  EXPECT_TRUE(has_note(k, "kept as a room"));
  EXPECT_NO_THROW(map::GlobalMap::build(k.scene));
}

TEST(WallPlanImport, APartialPartitionMakesOneRoomOfTwo) {
  Plan plan = noisy(testing::base_plan());
  plan.walls[7].p = map::Point(7, 7);  // the partition stops a metre short of the wall at y = 6
  const double t = 0.15;
  plan.rooms[2].centreline = {{0, 4}, {10, 4}, {10, 8}, {0, 8}};
  plan.rooms[2].minus_area = 4.0 * t;  // the two stubs standing in it
  const ImportResult r = import_json(testing::bim_json(plan));
  Expect ex;
  ex.rooms = {1, 2, 3};
  ex.doors = {101, 102, 103};
  check(r, plan, ex);
  EXPECT_TRUE(dropped_door(r, 104, "same room")) << import_summary(r);
}

TEST(WallPlanImport, AColumnStandingInARoomIsAHoleInIt) {
  Plan plan = noisy(testing::base_plan());
  plan.walls.push_back({{7, 1.8}, {7, 2.2}, 0.3});  // a 0.3 m x 0.7 m column in room 2
  plan.rooms[1].minus_area = 0.3 * 0.7;
  const ImportResult r = import_json(testing::bim_json(plan));
  check(r, plan, {});
  const sgraph::Room* room = r.scene.find_room(2);
  ASSERT_NE(room, nullptr);
  ASSERT_EQ(room->holes.size(), 1u);
  EXPECT_EQ(room->holes[0].size(), 4u);
}

TEST(WallPlanImport, ADoorRunningIntoACornerIsNarrowedToFitItsWalls) {
  Plan plan = testing::base_plan();
  plan.doors[0].at = 0.4;  // door 101, 0.9 m wide, 0.325 m from room 1's south-east corner
  const ImportResult r = import_json(testing::bim_json(plan));
  const sgraph::Doorway* d = r.scene.find_doorway(101);
  ASSERT_NE(d, nullptr) << import_summary(r);
  EXPECT_NEAR(d->width, 2 * (0.4 - 0.075), 0.01);
  EXPECT_TRUE(has_note(r, "door TAG 101: opening narrowed from 0.90 to 0.65 m"))
      << import_summary(r);
  EXPECT_NO_THROW(map::GlobalMap::build(r.scene));
}

TEST(WallPlanImport, IdsThatDisagreeWithTheGeometryAreNoted) {
  Plan plan = testing::base_plan();
  plan.doors[2].r2 = 9;  // door 103 joins rooms 2 and 3
  ImportResult r = import_json(testing::bim_json(plan));
  check(r, plan, {});
  EXPECT_TRUE(has_note(r, "door TAG 103 names rooms 2 and 9; the geometry joins rooms 2 and 3"))
      << import_summary(r);

  plan = testing::base_plan();
  plan.doors[3].r2 = 1;  // door 104 names rooms 3 and 1: room 4's only door
  r = import_json(testing::bim_json(plan));
  Expect ex;
  ex.ids_kept = false;
  const auto id_of = check(r, plan, ex);
  for (Id t : {1, 2, 3}) EXPECT_EQ(id_of.at(t), t);
  EXPECT_EQ(id_of.at(4), 100);  // past every id the file names (99)
  EXPECT_TRUE(has_note(r, "room 100")) << import_summary(r);
  EXPECT_TRUE(has_note(r, "door TAG 104 names rooms 3 and 1")) << import_summary(r);
}

TEST(WallPlanImport, IdsOfAnotherNumberingAreKeptAndTheOrderOfR1R2MeansNothing) {
  Plan plan = noisy(testing::base_plan());
  for (testing::DoorSpec& d : plan.doors) {
    std::swap(d.r1, d.r2);
    d.r1 += 10;
    d.r2 += 10;
  }
  const ImportResult r = import_json(testing::bim_json(plan));
  Expect ex;
  ex.ids_kept = false;
  const auto id_of = check(r, plan, ex);
  for (Id t : {1, 2, 3, 4}) EXPECT_EQ(id_of.at(t), t + 10);
  EXPECT_FALSE(has_note(r, "names rooms")) << import_summary(r);
}

TEST(WallPlanImport, ARoomNoDoorReachesIsLeftOutUnlessKept) {
  Plan plan = testing::base_plan();
  plan.doors.erase(plan.doors.begin() + 3);  // door 104, room 4's only one
  ImportResult r = import_json(testing::bim_json(plan));
  Expect ex;
  ex.rooms = {1, 2, 3};
  ex.doors = {101, 102, 103};
  check(r, plan, ex);
  EXPECT_TRUE(dropped(r, DroppedRegion::Why::Unreached));

  WallPlanSettings keep;
  keep.keep_unreached = true;
  r = import_json(testing::bim_json(plan), keep);
  ex.rooms = {1, 2, 3, 4};
  ex.ids_kept = false;
  const auto id_of = check(r, plan, ex);
  EXPECT_EQ(id_of.at(4), 100);
  EXPECT_TRUE(has_note(r, "no door reaches it")) << import_summary(r);
}

// A grid of cols x rows rooms of 4 m x 3 m, each joined to its east neighbour and the first
// column's rooms to their north neighbours.
Plan grid_plan(int cols, int rows) {
  const double w = 4, h = 3, t = 0.15;
  Plan p;
  for (int j = 0; j <= rows; ++j) p.walls.push_back({{0, j * h}, {cols * w, j * h}, t});
  for (int i = 0; i <= cols; ++i) p.walls.push_back({{i * w, 0}, {i * w, rows * h}, t});
  auto id = [&](int i, int j) { return static_cast<Id>(1 + i + j * cols); };
  long long tag = 1000;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      p.rooms.push_back(
          {id(i, j),
           {{i * w, j * h}, {(i + 1) * w, j * h}, {(i + 1) * w, (j + 1) * h}, {i * w, (j + 1) * h}},
           t / 2});
      const int vertical = rows + 1 + i + 1;  // the wall at x = (i + 1) w
      if (i + 1 < cols)
        p.doors.push_back(
            {vertical, j * h + 1.5, 0.9, tag++, id(i, j), id(i + 1, j), id(i, j), id(i + 1, j)});
      if (i == 0 && j + 1 < rows)
        p.doors.push_back({j + 1, 2.0, 0.9, tag++, id(0, j + 1), id(0, j), id(0, j), id(0, j + 1)});
    }
  return p;
}

TEST(WallPlanImport, AGridOfRoomsRotatedAndJittered) {
  Plan plan = noisy(grid_plan(6, 4));
  plan.rotate_deg = -33;
  const ImportResult r = import_json(testing::bim_json(plan));
  Expect ex;
  ex.rooms.clear();
  ex.doors.clear();
  for (const testing::TruthRoom& t : plan.rooms) ex.rooms.insert(t.id);
  for (const testing::DoorSpec& d : plan.doors) ex.doors.insert(d.tag);
  check(r, plan, ex);
  EXPECT_TRUE(r.dropped_doors.empty()) << import_summary(r);
}

// A regular grid of the size reported refused ("hole 1 is not inside the outline"), as
// drawn and turned and jittered: every room a rectangle without holes, every door found.
TEST(WallPlanImport, RegularGridsOfRoomsWithADoorInEverySharedWall) {
  for (const bool turned : {false, true}) {
    const Plan plan =
        turned ? noisy(testing::door_grid_plan(31, 32)) : testing::door_grid_plan(32, 31);
    ImportResult r;
    ASSERT_NO_THROW(r = import_json(testing::bim_json(plan))) << "turned " << turned;
    EXPECT_EQ(r.scene.rooms.size(), plan.rooms.size()) << "turned " << turned;
    EXPECT_EQ(r.scene.doorways.size(), plan.doors.size()) << "turned " << turned;
    for (const sgraph::Room& room : r.scene.rooms) {
      EXPECT_TRUE(room.holes.empty()) << "room " << room.id;
      if (!turned) {
        EXPECT_EQ(room.contour.size(), 4u) << "room " << room.id;
      }
    }
    EXPECT_NO_THROW(map::GlobalMap::build(r.scene)) << "turned " << turned;
  }
}

// Rooms drawn one by one, their walls' boxes overlapping at every corner and the doors' boxes
// touching the walls' ends: Boost.Geometry's union (without rescaling) refused grids from 3 x 1
// up ("could not be combined") or lost rooms from a 6 x 6 on. Every room and door, for
// the shapes of grid sizes the hostile pass tried, in both formats.
struct GridCase {
  int rows, cols;
};

std::vector<GridCase> grid_cases() {
  std::vector<GridCase> out;
  for (int r = 1; r <= 8; ++r)
    for (int c = 1; c <= 8; ++c) out.push_back({r, c});
  for (const GridCase g :
       {GridCase{16, 16}, GridCase{31, 32}, GridCase{32, 31}, GridCase{33, 33}, GridCase{48, 48},
        GridCase{70, 70}, GridCase{1, 70}, GridCase{70, 3}, GridCase{16, 48}})
    out.push_back(g);
  return out;
}

std::size_t shared_walls(const GridCase& g) {
  return static_cast<std::size_t>(g.rows * (g.cols - 1) + (g.rows - 1) * g.cols);
}

// As `snav import` reads a CSV: faces paired, the gaps of a door's width made doors.
ImportResult import_csv(const std::string& text) {
  const PairedWalls walls = pair_faces(parse_wall_plan(text, "walls.csv"));
  std::vector<Element> all = walls.walls;
  const std::vector<Element> gaps = doors_in_gaps(all);
  all.insert(all.end(), gaps.begin(), gaps.end());
  return import_wall_plan(all, {}, SourceKind::IsGraphsCsv, "walls.csv");
}

TEST(WallPlanImport, GridsOfRoomsDrawnRoomByRoomKeepEveryRoomAndDoor) {
  for (const GridCase& g : grid_cases()) {
    const std::string name = std::to_string(g.rows) + " x " + std::to_string(g.cols);
    const std::size_t rooms = static_cast<std::size_t>(g.rows * g.cols);
    ImportResult r;
    ASSERT_NO_THROW(r = import_json(testing::room_grid_json(g.rows, g.cols))) << "BIM " << name;
    ASSERT_EQ(r.scene.rooms.size(), rooms) << "BIM " << name;
    EXPECT_EQ(r.scene.doorways.size(), shared_walls(g)) << "BIM " << name;
    EXPECT_TRUE(r.dropped_doors.empty()) << "BIM " << name;
    // The doors and walls are 1 cm longer at each end (close_gap): a few cm^2 off a room.
    for (const sgraph::Room& room : r.scene.rooms) {
      EXPECT_NEAR(map::bg::area(outline(room)), 16.0, 0.1) << "BIM " << name << " room " << room.id;
    }
    // The file's ids agree with the geometry: each room keeps its own.
    EXPECT_EQ(r.scene.rooms.back().id, static_cast<Id>(rooms)) << "BIM " << name;
    ASSERT_NO_THROW(r = import_csv(testing::room_grid_csv(g.rows, g.cols))) << "CSV " << name;
    ASSERT_EQ(r.scene.rooms.size(), rooms) << "CSV " << name;
    EXPECT_EQ(r.scene.doorways.size(), shared_walls(g)) << "CSV " << name;
  }
}

// A CSV whose faces carry part of their wall's thickness (each row a box behind its face:
// two boxes side by side, overlapping, or apart) gives each opening once, at the wall's
// middle, not once for each box.
TEST(WallPlanImport, FacesOfPartOfTheWallsThicknessGiveOneDoorwayAnOpening) {
  const double pitch = 4.2, t = 0.2;
  for (const double face : {0.05, 0.1, 0.15, 0.2}) {
    const ImportResult r = import_csv(testing::room_grid_csv(3, 4, face, t));
    EXPECT_EQ(r.scene.rooms.size(), 12u) << "faces " << face << "\n" << import_summary(r);
    ASSERT_EQ(r.scene.doorways.size(), shared_walls({3, 4})) << "faces " << face << "\n"
                                                             << import_summary(r);
    std::set<std::pair<Id, Id>> joined;
    for (const sgraph::Doorway& d : r.scene.doorways) {
      EXPECT_TRUE(joined.insert(std::minmax(d.room1_id, d.room2_id)).second)
          << "faces " << face << ": rooms " << d.room1_id << " and " << d.room2_id << " twice";
      // The wall's middle is at k pitch - t / 2, the opening's at its row's or column's 2 m.
      auto on_wall = [&](double v) {
        return std::abs(v - (std::round((v + t / 2) / pitch) * pitch - t / 2)) < 1e-6;
      };
      auto mid_opening = [&](double v) {
        return std::abs(v - (std::floor(v / pitch) * pitch + 2.0)) < 1e-6;
      };
      EXPECT_TRUE((on_wall(d.pos.x) && mid_opening(d.pos.y)) ||
                  (on_wall(d.pos.y) && mid_opening(d.pos.x)))
          << "faces " << face << ": doorway " << d.id << " at " << d.pos.x << ", " << d.pos.y;
      EXPECT_NEAR(d.width, 0.9, 1e-6) << "faces " << face;
    }
  }
}

// Ids the import makes up count on from the largest the file holds; past the largest 64-bit
// id they would wrap round to negative ones, so they are then the smallest free ones.
TEST(WallPlanImport, MadeUpIdsNeverWrapRoundPastTheLargestId) {
  constexpr Id kMax = std::numeric_limits<Id>::max();
  EXPECT_EQ(fresh_ids(3, {4, 9}), (std::vector<Id>{10, 11, 12}));
  EXPECT_EQ(fresh_ids(2, {-5}), (std::vector<Id>{1, 2}));
  EXPECT_EQ(fresh_ids(1, {kMax - 1}), (std::vector<Id>{kMax}));
  EXPECT_EQ(fresh_ids(3, {1, 3, kMax}), (std::vector<Id>{2, 4, 5}));
  EXPECT_EQ(fresh_ids(2, {2, kMax - 1}), (std::vector<Id>{1, 3}));

  // A CSV's doorways are numbered after its TAGs: here the largest there is.
  std::string csv = testing::room_grid_csv(2, 2);
  const std::size_t first = csv.find('\n') + 1;
  csv.replace(first, csv.find(',', first) - first, std::to_string(kMax));
  const ImportResult r = import_csv(csv);
  ASSERT_EQ(r.scene.doorways.size(), 4u) << import_summary(r);
  std::set<Id> ids;
  for (const sgraph::Doorway& d : r.scene.doorways) {
    EXPECT_GT(d.id, 0) << import_summary(r);
    ids.insert(d.id);
  }
  EXPECT_EQ(ids.size(), 4u);
  for (const Element& e : pair_faces(parse_wall_plan(csv, "walls.csv")).walls)
    EXPECT_FALSE(ids.count(e.tag)) << "doorway id " << e.tag << " is a wall's TAG";

  // A BIM plan naming the largest id, with a room no door reaches, kept: it is numbered afresh.
  std::vector<Element> els = parse_wall_plan(testing::room_grid_json(1, 3), "plan.json");
  std::vector<Element> plan;
  for (const Element& e : els)
    if (e.type != Element::Type::Door || e.r1 == 1) plan.push_back(e);  // the door of rooms 1, 2
  ASSERT_EQ(plan.size() + 1, els.size());
  plan.back().r1 = kMax;
  plan.back().r2 = kMax - 1;
  WallPlanSettings st;
  st.keep_unreached = true;
  const ImportResult b = import_wall_plan(plan, st);
  ASSERT_EQ(b.scene.rooms.size(), 3u) << import_summary(b);
  std::set<Id> room_ids;
  for (const sgraph::Room& room : b.scene.rooms) {
    EXPECT_GT(room.id, 0) << import_summary(b);
    room_ids.insert(room.id);
  }
  EXPECT_EQ(room_ids, (std::set<Id>{1, kMax - 1, kMax})) << import_summary(b);
  EXPECT_NO_THROW(map::GlobalMap::build(b.scene));
}

// `snav map` refuses a scene file over the input limit unread, so the import refuses to write
// one: a map with 30% salt noise makes a room of thousands of holes (here 1.4 MiB of scene
// from a 1 MB image, under a limit of 1 MiB).
TEST(BuildingImport, RefusesASceneLargerThanTheLoaderReads) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("snav_salt_map_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  OccupancyMap salt;
  salt.width = salt.height = 1000;
  std::mt19937 rng(2);
  std::bernoulli_distribution occupied(0.3);
  for (int k = 0; k < salt.width * salt.height; ++k)
    salt.cells.push_back(occupied(rng) ? kOccupied : kFree);
  const std::string yaml = (dir / "salt.yaml").string();
  write_occupancy_map(salt, yaml);
  ::setenv("SNAV_MAX_INPUT_MB", "1", 1);
  try {
    import_building(yaml, {});
    ADD_FAILURE() << "a scene over the loader's limit was accepted";
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(e.reason().find("above the 1.0 MiB a scene file may be"), std::string::npos)
        << e.what();
    EXPECT_NE(e.reason().find("holes"), std::string::npos) << e.what();
    EXPECT_NE(e.fix().find("SNAV_MAX_INPUT_MB"), std::string::npos) << e.what();
  }
  ::unsetenv("SNAV_MAX_INPUT_MB");
  std::filesystem::remove_all(dir);
}

// A 55 m door builds into a map from memory, but the scene's loader (as `snav map` reads the
// file) refuses a doorway wider than 50 m: the import checks the text it would write.
TEST(BuildingImport, RefusesAPlanWhoseSceneTheLoaderWouldRefuse) {
  Plan plan;
  plan.walls = {{{0, 0}, {60, 0}, 0.2},
                {{60, 0}, {60, 10}, 0.2},
                {{0, 10}, {60, 10}, 0.2},
                {{0, 0}, {0, 10}, 0.2},
                {{0, 5}, {60, 5}, 0.2}};
  plan.doors = {{4, 30.0, 55.0, 7, 1, 2, 1, 2}};
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("snav_wide_door_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << testing::bim_json(plan);
  // The plan itself is sound: its rooms and the door are found.
  const ImportResult r = import_json(testing::bim_json(plan));
  ASSERT_EQ(r.scene.doorways.size(), 1u) << import_summary(r);
  EXPECT_GT(r.scene.doorways[0].width, 50.0);
  try {
    import_building(path.string(), {});
    ADD_FAILURE() << "a scene with a 55 m doorway was accepted";
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(e.reason().find("does not make a map"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("out of range"), std::string::npos) << e.what();
    EXPECT_EQ(e.element(), "doorway 7") << e.what();
  }
  std::filesystem::remove(path);
}

TEST(WallPlanImport, RefusesBadSettingsAndPlansThatEncloseNothing) {
  auto refusal = [](const WallPlanSettings& st) -> std::string {
    try {
      import_wall_plan({}, st);
    } catch (const std::invalid_argument& e) {
      return e.what();
    } catch (const sgraph::SceneError&) {
    }
    return "accepted";
  };
  WallPlanSettings st;
  st.min_room_area = -1;
  EXPECT_NE(refusal(st).find("min_room_area"), std::string::npos);
  st = {};
  st.door_probe = 0;
  EXPECT_NE(refusal(st).find("door_probe"), std::string::npos);
  st = {};
  st.pairing.max_gap = 0.01;  // the pairing's settings are checked with the plan's
  EXPECT_NE(refusal(st).find("max_gap"), std::string::npos);
  EXPECT_EQ(refusal({}), "accepted");
  // One lone wall encloses nothing; doors alone are not walls.
  const std::string wall =
      R"([{"type": "wall", "TAG": 1, "X-min": 0, "Y-min": 0, "Z-min": 0, "X-nor": 0, "Y-nor": 1, "Length": 4, "thickness": 0.2}])";
  EXPECT_THROW(import_json(wall), sgraph::SceneError);
  const std::string door =
      R"([{"type": "door", "TAG": 1, "X-min": 0, "Y-min": 0, "Z-min": 0, "X-nor": 0, "Y-nor": 1, "Length": 1, "thickness": 0.2, "r1": 1, "r2": 2}])";
  EXPECT_THROW(import_json(door), sgraph::SceneError);
}

TEST(WallPlanImport, TheSvgDrawsWallsAndDoorsUnderTheRooms) {
  const Plan plan = testing::base_plan();
  const std::vector<Element> els = parse_wall_plan(testing::bim_json(plan), "plan.json");
  const std::string svg = wall_plan_svg(import_wall_plan(els), els);
  EXPECT_NE(svg.find("fill=\"#999\""), std::string::npos);
  EXPECT_NE(svg.find("fill=\"#8b5a2b\""), std::string::npos);
  EXPECT_LT(svg.find("#8b5a2b"), svg.find(">room 1<"));
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace snav::building
