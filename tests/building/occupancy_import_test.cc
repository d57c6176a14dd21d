// Occupancy import end to end, on maps made here: scenes rasterised, roughened as real maps
// are (salt and pepper, broken walls, furniture, clutter outside, a turned frame), imported,
// and held against the scene they came from.
#include "snav/building/occupancy_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <map>
#include <random>

#include "snav/building/segmentation_score.h"
#include "snav/sgraph/grid_building.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sgraph/scene_writer.h"
#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

using map::Point;

struct Frame {  // a rigid motion of the plane
  double angle = 0, dx = 0, dy = 0;
  Point operator()(const Point& p) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * p.x() - s * p.y() + dx, s * p.x() + c * p.y() + dy};
  }
};

sgraph::Vec2 vec(const Point& p) { return {p.x(), p.y()}; }

// The scene with every room as its contour, moved by `f`: a building not aligned with the grid.
sgraph::Scene moved(const sgraph::Scene& scene, const Frame& f) {
  const map::GlobalMap gm = map::GlobalMap::build(scene);
  sgraph::Scene out;
  for (const map::RoomContour& rc : gm.rooms()) {
    sgraph::Room room;
    room.id = rc.id;
    room.center_given = false;
    auto ring = [&](const auto& r) {
      std::vector<sgraph::Vec2> pts;
      for (std::size_t k = 0; k + 1 < r.size(); ++k) pts.push_back(vec(f(r[k])));
      return pts;
    };
    room.contour = ring(rc.polygon.outer());
    for (const auto& inner : rc.polygon.inners()) room.holes.push_back(ring(inner));
    out.rooms.push_back(room);
  }
  out.doorways = scene.doorways;
  for (sgraph::Doorway& d : out.doorways) d.pos = vec(f(Point(d.pos.x, d.pos.y)));
  return out;
}

sgraph::Scene grid_building(int rows, int cols, std::uint32_t seed) {
  sgraph::GridBuildingSpec spec;
  spec.rows = rows;
  spec.cols = cols;
  spec.room_width = 3.6;
  spec.room_depth = 3.2;
  spec.seed = seed;
  return sgraph::make_grid_building(spec);
}

// Walls broken open between neighbours that share no doorway: a gap of `width` (narrower
// than a door) at the middle of each such wall, `count` of them.
void break_walls(sgraph::Scene& scene, int cols, double width, int count) {
  auto joined = [&](sgraph::Id a, sgraph::Id b) {
    for (const sgraph::Doorway& d : scene.doorways)
      if ((d.room1_id == a && d.room2_id == b) || (d.room1_id == b && d.room2_id == a)) return true;
    return false;
  };
  const auto rooms = scene.rooms;
  sgraph::Id next = 900;
  for (const sgraph::Room& a : rooms) {
    const sgraph::Id right = a.id + 1;
    if (count == 0) break;
    if ((a.id - 1) % cols == cols - 1 || joined(a.id, right)) continue;
    const sgraph::Room* b = scene.find_room(right);
    scene.doorways.push_back({next++, a.id, right, {(a.center.x + b->center.x) / 2, a.center.y},
                              width, sgraph::DoorState::Open, {}});
    --count;
  }
}

// The L-shaped hall, a room with a column, a corridor and a room off it; doorways of 0.8 to
// 1.2 m.
sgraph::Scene hand_built() {
  sgraph::Scene s;
  auto room = [&](sgraph::Id id, std::vector<sgraph::Vec2> contour) {
    sgraph::Room r;
    r.id = id;
    r.contour = std::move(contour);
    r.center_given = false;
    s.rooms.push_back(r);
    return &s.rooms.back();
  };
  room(1, {{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 6}, {0, 6}});
  room(2, {{6.15, 0}, {10, 0}, {10, 3}, {6.15, 3}})->holes = {{{7.8, 1.3}, {8.2, 1.3}, {8.2, 1.7}, {7.8, 1.7}}};
  room(3, {{3.15, 3.15}, {10, 3.15}, {10, 4.65}, {3.15, 4.65}});
  room(4, {{3.15, 4.8}, {7, 4.8}, {7, 7}, {3.15, 7}});
  s.doorways = {{1001, 1, 2, {6.075, 1.5}, 0.9, sgraph::DoorState::Open, {}},
                {1002, 1, 3, {3.075, 3.9}, 0.8, sgraph::DoorState::Open, {}},
                {1003, 2, 3, {9.0, 3.075}, 1.2, sgraph::DoorState::Open, {}},
                {1004, 3, 4, {5.0, 4.725}, 0.9, sgraph::DoorState::Open, {}}};
  return s;
}

struct Noise {
  double salt = 0;    // share of free cells made occupied
  double pepper = 0;  // share of occupied cells made free
  int clutter = 0;    // furniture blobs inside rooms, 0.12 to 0.2 m in radius
  bool outside = false;  // a free patch with clutter beyond the walls, and free specks
  bool unknown_beyond = false;  // unknown, not occupied, beyond 0.3 m of wall (never seen)
  std::uint32_t seed = 7;
};

void roughen(OccupancyMap& m, const map::GlobalMap& truth, const Noise& n) {
  std::mt19937 rng(n.seed);
  std::uniform_real_distribution<double> u(0, 1);
  auto disc = [&](const Point& c, double radius, std::int8_t value) {
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x)
        if (map::bg::distance(m.to_world(x + 0.5, y + 0.5), c) <= radius)
          m.cells[static_cast<std::size_t>(y) * m.width + x] = value;
  };
  const map::Box& b = truth.bounds();
  for (int k = 0; k < n.clutter;) {
    // Drawn in sequence: the order of a call's arguments is the compiler's choice.
    const double uy = u(rng), ux = u(rng);  // y first, as GCC drew them
    const Point p(b.min_corner().x() + ux * (b.max_corner().x() - b.min_corner().x()),
                  b.min_corner().y() + uy * (b.max_corner().y() - b.min_corner().y()));
    if (truth.wall_distance(p) < 0.9) continue;  // furniture clear of walls and doorways
    disc(p, 0.12 + 0.08 * u(rng), kOccupied);
    ++k;
  }
  if (n.outside) {
    // A yard seen through a window: free, with two obstacles, beyond the walls.
    const double x0 = b.max_corner().x() + 0.8, y0 = b.min_corner().y() + 0.5;
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const Point p = m.to_world(x + 0.5, y + 0.5);
        if (p.x() > x0 && p.x() < x0 + 2 && p.y() > y0 && p.y() < y0 + 3)
          m.cells[static_cast<std::size_t>(y) * m.width + x] = kFree;
      }
    disc(Point(x0 + 0.7, y0 + 1), 0.2, kOccupied);
    disc(Point(x0 + 1.3, y0 + 2.2), 0.15, kOccupied);
    for (int k = 0; k < 20; ++k) {
      const double uy = u(rng), ux = u(rng);  // y first, as GCC drew them
      const Point p(b.min_corner().x() - 0.3 * ux, b.min_corner().y() + uy * 3);
      const Point g = m.to_grid(p);
      m.cells[static_cast<std::size_t>(g.y()) * m.width + static_cast<int>(g.x())] = kFree;
    }
  }
  if (n.unknown_beyond)
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        std::int8_t& c = m.cells[static_cast<std::size_t>(y) * m.width + x];
        if (c == kOccupied && truth.wall_distance(m.to_world(x + 0.5, y + 0.5)) < -0.3) c = kUnknown;
      }
  for (auto& c : m.cells) {
    if (c == kFree && u(rng) < n.salt) {
      c = kOccupied;
    } else if (c == kOccupied && u(rng) < n.pepper) {
      c = kFree;
    }
  }
}

struct Case {
  std::string name;
  sgraph::Scene truth;
  Noise noise;
  double padding = 0.5;
  double origin_yaw = 0;  // the map's frame turned after rasterising
  int expected_rooms = -1;     // -1: the truth's rooms
  int expected_doorways = -1;  // -1: the truth's doorways of a door's width
};

struct Scores {
  SegmentationScore labels, outlines;
};

// Imports the case's map and checks it against the truth; returns the scores.
Scores check_case(const Case& c, const SegmentationSettings& settings = {}) {
  SCOPED_TRACE(c.name);
  const map::GlobalMap truth = map::GlobalMap::build(c.truth);
  OccupancyMap occ = rasterize_map(truth, 0.05, c.padding);
  const LabelGrid truth_labels = rasterize_rooms(truth, occ);
  roughen(occ, truth, c.noise);
  // The truth in the import's frame: the grid turned about its corner by the origin's yaw.
  const OccupancyMap before = occ;
  occ.origin_yaw = c.origin_yaw;
  occ.origin_x += 1.25;
  occ.origin_y -= 0.5;
  auto to_import = [&](const Point& p) {
    const Point g = before.to_grid(p);
    return occ.to_world(g.x(), g.y());
  };

  const Segmentation seg = segment_rooms(occ, settings);
  const ImportResult r = import_segmentation(occ, seg, settings);
  EXPECT_EQ(r.kind, SourceKind::Occupancy);
  Scores out;
  out.labels = score_segmentation(seg.labels, truth_labels);
  map::GlobalMap gm;
  try {
    gm = map::GlobalMap::build(r.scene);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "the imported scene does not build: " << e.what() << "\n" << import_summary(r);
    return out;
  }
  out.outlines = score_segmentation(rasterize_rooms(gm, occ), truth_labels);
  for (const DroppedDoor& d : r.dropped_doors) ADD_FAILURE() << d.element << ": " << d.why;

  const int want_rooms = c.expected_rooms >= 0 ? c.expected_rooms : static_cast<int>(c.truth.rooms.size());
  EXPECT_EQ(static_cast<int>(r.scene.rooms.size()), want_rooms) << import_summary(r);
  EXPECT_EQ(seg.rooms, static_cast<int>(r.scene.rooms.size()));  // ids are the labels

  // Each truth room's best-overlapping imported room, and their areas.
  std::map<std::pair<int, int>, int> overlap;
  for (std::size_t k = 0; k < occ.cells.size(); ++k)
    if (seg.labels.cells[k] > 0 && truth_labels.cells[k] > 0) ++overlap[{truth_labels.cells[k], seg.labels.cells[k]}];
  std::map<sgraph::Id, std::pair<sgraph::Id, int>> match;
  for (const auto& [pair, n] : overlap)
    if (n > match[pair.first].second) match[pair.first] = {pair.second, n};
  if (c.expected_rooms < 0) {
    for (const map::RoomContour& t : truth.rooms()) {
      const map::RoomContour* ours = gm.room(match[t.id].first);
      if (ours == nullptr) {
        ADD_FAILURE() << "truth room " << t.id << " not recovered";
        continue;
      }
      EXPECT_NEAR(ours->area / t.area, 1.0, 0.05) << "truth room " << t.id;
    }
  }

  int want_doors = 0;
  for (const sgraph::Doorway& t : c.truth.doorways) {
    if (t.state != sgraph::DoorState::Open || t.width < settings.min_door_width) continue;
    ++want_doors;
    if (c.expected_doorways >= 0) continue;
    const sgraph::Id a = match[t.room1_id].first, b = match[t.room2_id].first;
    const Point at = to_import(Point(t.pos.x, t.pos.y));
    const sgraph::Doorway* found = nullptr;
    for (const sgraph::Doorway& d : r.scene.doorways)
      if (((d.room1_id == a && d.room2_id == b) || (d.room1_id == b && d.room2_id == a)) &&
          (!found || std::hypot(d.pos.x - at.x(), d.pos.y - at.y()) <
                         std::hypot(found->pos.x - at.x(), found->pos.y - at.y())))
        found = &d;
    if (found == nullptr) {
      ADD_FAILURE() << "doorway " << t.id << " not found\n" << import_summary(r);
      continue;
    }
    EXPECT_LT(std::hypot(found->pos.x - at.x(), found->pos.y - at.y()), 0.3) << "doorway " << t.id;
    EXPECT_NEAR(found->width / t.width, 1.0, 0.2) << "doorway " << t.id;
  }
  EXPECT_EQ(static_cast<int>(r.scene.doorways.size()),
            c.expected_doorways >= 0 ? c.expected_doorways : want_doors)
      << import_summary(r);

  EXPECT_GE(out.labels.precision, 0.9);
  EXPECT_GE(out.labels.recall, 0.9);
  EXPECT_GE(out.labels.mcc, 0.9);
  EXPECT_GE(out.outlines.precision, 0.9);
  EXPECT_GE(out.outlines.recall, 0.9);
  EXPECT_GE(out.outlines.mcc, 0.9);
  std::cout << "[ score    ] " << c.name << ": labels P " << out.labels.precision << " R "
            << out.labels.recall << " MCC " << out.labels.mcc << "; outlines P " << out.outlines.precision
            << " R " << out.outlines.recall << " MCC " << out.outlines.mcc << "\n";
  return out;
}

TEST(OccupancyImport, CleanGridBuilding) {
  check_case({"grid 2x3 clean", grid_building(2, 3, 3), {}, 0.5, 0.0, -1, -1});
}

TEST(OccupancyImport, GridBuilding4x4InATurnedFrame) {
  check_case({"grid 4x4, origin yaw 0.6", grid_building(4, 4, 11), {}, 0.5, 0.6, -1, -1});
}

TEST(OccupancyImport, HandBuiltLShapeColumnAndCorridor) {
  check_case({"hand-built", hand_built(), {}, 0.5, 0.0, -1, -1});
}

TEST(OccupancyImport, HandBuiltRotatedAndNoisy) {
  Noise n;
  n.salt = 0.01;
  n.pepper = 0.01;
  n.clutter = 3;
  n.seed = 5;
  check_case({"hand-built, raster turned 25 deg, yaw -0.4, noise",
              moved(hand_built(), {25 * M_PI / 180, 3, -1}), n, 0.5, -0.4, -1, -1});
}

TEST(OccupancyImport, NoisyGridWithBrokenWallsClutterAndAYard) {
  sgraph::Scene s = grid_building(3, 3, 21);
  break_walls(s, 3, 0.2, 2);
  Noise n;
  n.salt = 0.02;
  n.pepper = 0.02;
  n.clutter = 6;
  n.outside = true;
  n.seed = 9;
  check_case({"grid 3x3, raster turned 30 deg, yaw 0.3, broken walls, clutter, yard",
              moved(s, {30 * M_PI / 180, 0, 0}), n, 3.5, 0.3, -1, -1});
}

TEST(OccupancyImport, OtherSeedsAnglesAndShapes) {
  // Not one fixture: other buildings, turns and noise, the same bounds.
  const struct {
    int rows, cols;
    std::uint32_t seed;
    double degrees, yaw;
  } variants[] = {{2, 4, 31, 12, -1.1}, {3, 2, 32, 47, 2.0}, {4, 3, 33, 73, 0.0}};
  for (const auto& v : variants) {
    sgraph::Scene s = grid_building(v.rows, v.cols, v.seed);
    break_walls(s, v.cols, 0.25, 1);
    Noise n;
    n.salt = 0.01;
    n.pepper = 0.01;
    n.clutter = 4;
    n.unknown_beyond = v.seed % 2 == 1;
    n.seed = v.seed;
    check_case({"grid " + std::to_string(v.rows) + "x" + std::to_string(v.cols) + " seed " +
                    std::to_string(v.seed) + ", turned " + std::to_string(v.degrees) + " deg, yaw " +
                    std::to_string(v.yaw),
                moved(s, {v.degrees * M_PI / 180, -2, 5}), n, 0.5, v.yaw, -1, -1});
  }
}

TEST(OccupancyImport, WideOpeningsJoinRoomsNarrowOnesPartThem) {
  // Rooms 1-2 meet along 3 m (one room); 3-4 through 0.3 m (apart, no doorway).
  sgraph::Scene s = grid_building(2, 2, 1);
  s.doorways.clear();
  auto between = [&](sgraph::Id a, sgraph::Id b, double width) {
    const sgraph::Room& ra = *s.find_room(a);
    const sgraph::Room& rb = *s.find_room(b);
    s.doorways.push_back({static_cast<sgraph::Id>(s.doorways.size() + 1), a, b,
                          {(ra.center.x + rb.center.x) / 2, (ra.center.y + rb.center.y) / 2}, width,
                          sgraph::DoorState::Open, {}});
  };
  between(1, 2, 3.0);
  between(1, 3, 0.9);
  between(2, 4, 0.9);
  between(3, 4, 0.3);
  const map::GlobalMap truth = map::GlobalMap::build(s);
  const OccupancyMap occ = rasterize_map(truth, 0.05, 0.5);
  const SegmentationSettings settings;
  const Segmentation seg = segment_rooms(occ, settings);
  const ImportResult r = import_segmentation(occ, seg, settings);
  EXPECT_EQ(r.scene.rooms.size(), 3u) << import_summary(r);
  EXPECT_EQ(r.scene.doorways.size(), 2u) << import_summary(r);
  // One room holds both sides of the wide opening.
  auto label_of = [&](const sgraph::Room& room) {
    const Point g = occ.to_grid(Point(room.center.x, room.center.y));
    return seg.labels.at(static_cast<int>(g.x()), static_cast<int>(g.y()));
  };
  EXPECT_EQ(label_of(s.rooms[0]), label_of(s.rooms[1]));
  EXPECT_NE(label_of(s.rooms[2]), label_of(s.rooms[3]));
  EXPECT_NO_THROW(map::GlobalMap::build(r.scene));
}

TEST(OccupancyImport, DropsSpecksAndRegionsNoDoorwayReaches) {
  Noise n;
  n.outside = true;
  Case c{"grid 1x2 with a yard", grid_building(1, 2, 4), n, 3.5, 0.0, -1, -1};
  const map::GlobalMap truth = map::GlobalMap::build(c.truth);
  OccupancyMap occ = rasterize_map(truth, 0.05, c.padding);
  roughen(occ, truth, n);
  const SegmentationSettings settings;
  const ImportResult r = import_segmentation(occ, segment_rooms(occ, settings), settings);
  EXPECT_EQ(r.scene.rooms.size(), 2u) << import_summary(r);
  ASSERT_EQ(r.dropped.size(), 1u) << import_summary(r);
  EXPECT_EQ(r.dropped[0].why, DroppedRegion::Why::Unreached);
  EXPECT_NEAR(r.dropped[0].area, 6.0 - 0.2, 0.4);
  bool specks = false;
  for (const std::string& note : r.notes) specks = specks || note.find("specks") != std::string::npos;
  EXPECT_TRUE(specks) << import_summary(r);
  // The drawing holds the map's image and every room.
  const std::string svg = occupancy_import_svg(r, occ);
  EXPECT_NE(svg.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(svg.find(">room 2<"), std::string::npos);
}

TEST(OccupancyImport, FromFilesToASceneFileAndBack) {
  // The export and the import as the CLI chains them: a scene rasterised and written as a
  // map_server map, read back, imported, written as a scene and loaded.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("snav_occ_import_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  const map::GlobalMap truth = map::GlobalMap::build(hand_built());
  const std::string yaml = (dir / "floor.yaml").string();
  write_occupancy_map(rasterize_map(truth, 0.05, 0.5), yaml);
  const ImportResult r = import_occupancy(yaml, SegmentationSettings{});
  EXPECT_EQ(r.source, yaml);
  ASSERT_EQ(r.scene.rooms.size(), 4u) << import_summary(r);
  EXPECT_EQ(r.scene.doorways.size(), 4u) << import_summary(r);
  std::size_t holes = 0;
  for (const sgraph::Room& room : r.scene.rooms) holes += room.holes.size();
  EXPECT_EQ(holes, 1u);  // the column
  const std::string scene_path = (dir / "floor_scene.yaml").string();
  std::ofstream(scene_path) << sgraph::scene_to_yaml(r.scene, "imported from floor.yaml");
  const sgraph::LoadedScene back = sgraph::load_scene(scene_path);
  EXPECT_EQ(back.scene.rooms.size(), 4u);
  EXPECT_NO_THROW(map::GlobalMap::build(back.scene));
  // A refused map reaches the caller as the SceneError the CLI prints.
  std::ofstream((dir / "bad.yaml").string()) << "image: none.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  EXPECT_THROW(import_occupancy((dir / "bad.yaml").string(), SegmentationSettings{}), sgraph::SceneError);
  std::filesystem::remove_all(dir);
}

TEST(SegmentationSettings, ValidateNamesTheSetting) {
  SegmentationSettings s;
  EXPECT_NO_THROW(s.validate());
  s.max_door_width = 0.4;
  try {
    s.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_door_width"), std::string::npos);
  }
  s = {};
  s.min_room_area = -1;
  EXPECT_THROW(segment_rooms(OccupancyMap{}, s), std::invalid_argument);
}

}  // namespace
}  // namespace snav::building
