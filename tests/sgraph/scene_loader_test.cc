#include "snav/sgraph/scene_loader.h"

#include <gtest/gtest.h>

#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_writer.h"
#include "test_support.h"

namespace snav::sgraph {
namespace {

using test::doorway_yaml;
using test::rect_room_yaml;
using test::scene_yaml;

// Expects a SceneError whose message holds every fragment.
void expect_refused(const std::string& text, const std::vector<std::string>& fragments) {
  try {
    parse_scene(text, "bad.yaml");
    FAIL() << "accepted a scene that must be refused";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

TEST(SceneLoader, ReadsRoomsAndDoorwaysFieldForField) {
  const LoadedScene s = parse_scene(test::two_room_scene(), "two.yaml");
  ASSERT_EQ(s.scene.rooms.size(), 2u);
  const Room& r = s.scene.rooms[0];
  EXPECT_EQ(r.id, 1);
  EXPECT_EQ(r.name, "kitchen");
  EXPECT_DOUBLE_EQ(r.center.x, 2.0);
  EXPECT_DOUBLE_EQ(r.center.y, 1.5);
  EXPECT_DOUBLE_EQ(r.length.x, 4.0);
  ASSERT_EQ(r.x_planes.size(), 2u);
  EXPECT_DOUBLE_EQ(r.x_planes[1].d, -4.0);
  EXPECT_EQ(r.where.line, 2);
  ASSERT_EQ(s.scene.doorways.size(), 1u);
  const Doorway& d = s.scene.doorways[0];
  EXPECT_EQ(d.room1_id, 1);
  EXPECT_EQ(d.room2_id, 2);
  EXPECT_DOUBLE_EQ(d.pos.x, 4.1);
  EXPECT_DOUBLE_EQ(d.width, 0.9);
  EXPECT_EQ(d.state, DoorState::Open);
  EXPECT_EQ(s.scene.find_room_by_name("lobby")->id, 2);
  EXPECT_EQ(s.scene.find_doorway(100)->room2_id, 2);
}

TEST(SceneLoader, JsonIsReadAsYaml) {
  const std::string json = R"({"default_door_width": 0.8, "rooms": [
    {"id": 1, "room_length": {"x": 4, "y": 3, "z": 0},
     "room_center": {"position": {"x": 2, "y": 1.5, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
     "x_planes": [{"id": 10, "nx": 1, "ny": 0, "nz": 0, "d": 0}, {"id": 11, "nx": -1, "ny": 0, "nz": 0, "d": 4}],
     "y_planes": [{"id": 12, "nx": 0, "ny": 1, "nz": 0, "d": 0}, {"id": 13, "nx": 0, "ny": -1, "nz": 0, "d": 3}]}],
    "doorways": []})";
  const LoadedScene s = parse_scene(json, "scene.json");
  ASSERT_EQ(s.scene.rooms.size(), 1u);
  EXPECT_DOUBLE_EQ(s.scene.default_door_width, 0.8);
  EXPECT_DOUBLE_EQ(s.scene.rooms[0].x_planes[1].nx, -1.0);
}

TEST(SceneLoader, DefaultWidthAndClosedState) {
  const std::string text =
      "default_door_width: 1.1\nrooms:\n" + rect_room_yaml(1, 0, 4, 0, 3) +
      rect_room_yaml(2, 4.2, 8, 0, 3) +
      "doorways:\n  - {id: 7, room1_id: 1, room2_id: 2, door_pos_w: {x: 4.1, y: 1, z: 0}, "
      "state: closed}\n";
  const LoadedScene s = parse_scene(text, "t.yaml");
  EXPECT_DOUBLE_EQ(s.scene.doorways[0].width, 1.1);
  EXPECT_EQ(s.scene.doorways[0].state, DoorState::Closed);
}

TEST(SceneLoader, Ros2EchoStreamTakesLastWholeMessageAndIgnoresUnknownFields) {
  const std::string first = "header: {stamp: {sec: 1, nanosec: 0}, frame_id: map}\nrooms:\n" +
                            rect_room_yaml(1, 0, 4, 0, 3);
  const std::string second = "header: {stamp: {sec: 2, nanosec: 0}, frame_id: map}\nrooms:\n" +
                             rect_room_yaml(1, 0, 4, 0, 3) +
                             "    cluster_center: {position: {x: 1, y: 1, z: 0}}\n"
                             "    cluster_array: {markers: []}\n    planes: []\n" +
                             rect_room_yaml(2, 4.2, 8, 0, 3);
  const std::string cut = "header: {stamp: {sec: 3}}\nrooms:\n  - id: 1\n    room_len";
  const LoadedScene s = parse_scene(first + "---\n" + second + "---\n" + cut, "echo.yaml");
  EXPECT_EQ(s.scene.rooms.size(), 2u);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("cut off"), std::string::npos);
  // Line numbers count from the start of the file, not of the message.
  const int second_start = 1 + static_cast<int>(std::count(first.begin(), first.end(), '\n')) + 1;
  EXPECT_EQ(s.scene.rooms[0].where.line, second_start + 2);
}

TEST(SceneLoader, DoorwaysFromASecondFile) {
  const std::string rooms =
      test::write_temp("rooms_only.yaml", "rooms:\n" + rect_room_yaml(1, 0, 4, 0, 3) +
                                              rect_room_yaml(2, 4.2, 8, 0, 3) + "---\n");
  const std::string doors =
      test::write_temp("doors.yaml", "doorways:\n" + doorway_yaml(5, 1, 2, 4.1, 2.0) + "---\n");
  const LoadedScene s = load_scene(rooms, doors);
  ASSERT_EQ(s.scene.doorways.size(), 1u);
  EXPECT_EQ(s.scene.doorways[0].id, 5);
  EXPECT_NE(s.scene.doorways[0].where.file.find("doors.yaml"), std::string::npos);
}

TEST(SceneLoaderRefuses, UnparseableTextWithLine) {
  expect_refused("rooms:\n  - id: 1\n    room_center: {position: {x: 1, y: 2\n",
                 {"bad.yaml:", "unparseable"});
}

TEST(SceneLoaderRefuses, MissingFile) {
  EXPECT_THROW(load_scene("/nonexistent/scene.yaml"), SceneError);
}

TEST(SceneLoaderRefuses, EmptyRoomsList) { expect_refused("rooms: []\n", {"no rooms"}); }

TEST(SceneLoaderRefuses, NotEnoughPlanes) {
  std::string room = rect_room_yaml(3, 0, 4, 0, 3);
  room = room.substr(0, room.find("    y_planes:")) +
         "    y_planes:\n      - {id: 33, nx: 0, ny: 1, nz: 0, d: 0}\n";
  expect_refused(scene_yaml({room}, {}), {"bad.yaml:2:", "room 3", "not enough planes"});
}

TEST(SceneLoaderRefuses, CorridorWithoutLength) {
  const std::string room =
      "  - id: 4\n    room_length: {x: 0, y: 0, z: 0}\n"
      "    room_center: {position: {x: 5, y: 1, z: 0}}\n    x_planes: []\n"
      "    y_planes:\n      - {id: 1, nx: 0, ny: 1, nz: 0, d: 0}\n"
      "      - {id: 2, nx: 0, ny: 1, nz: 0, d: -2}\n";
  expect_refused(scene_yaml({room}, {}), {"room 4", "corridor", "room_length.x"});
}

TEST(SceneLoaderRefuses, NonFiniteNumber) {
  std::string room = rect_room_yaml(1, 0, 4, 0, 3);
  room.replace(room.find("d: -4"), 5, "d: .nan");
  expect_refused(scene_yaml({room}, {}), {"bad.yaml:", "room 1", "not finite"});
}

TEST(SceneLoaderRefuses, HugeNumber) {
  std::string room = rect_room_yaml(1, 0, 4, 0, 3);
  room.replace(room.find("d: -4"), 5, "d: -4e12");
  expect_refused(scene_yaml({room}, {}), {"room 1", "implausibly large"});
}

TEST(SceneLoaderRefuses, NumberThatIsText) {
  std::string room = rect_room_yaml(1, 0, 4, 0, 3);
  room.replace(room.find("d: -4"), 5, "d: four");
  expect_refused(scene_yaml({room}, {}), {"room 1", "not a number"});
}

TEST(SceneLoaderRefuses, ZeroOrNegativeWidth) {
  const auto rooms =
      std::vector<std::string>{rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 4.2, 8, 0, 3)};
  expect_refused(scene_yaml(rooms, {doorway_yaml(100, 1, 2, 4.1, 1.5, 0.0)}),
                 {"doorway 100", "width must be positive"});
  expect_refused(scene_yaml(rooms, {doorway_yaml(100, 1, 2, 4.1, 1.5, -0.5)}),
                 {"doorway 100", "width"});
}

TEST(SceneLoaderRefuses, DuplicateIds) {
  expect_refused(scene_yaml({rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(1, 4.2, 8, 0, 3)}, {}),
                 {"room 1", "duplicate room id", "line 2"});
  const auto rooms =
      std::vector<std::string>{rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 4.2, 8, 0, 3)};
  expect_refused(scene_yaml(rooms, {doorway_yaml(9, 1, 2, 4.1, 1), doorway_yaml(9, 1, 2, 4.1, 2)}),
                 {"doorway 9", "duplicate doorway id"});
}

TEST(SceneLoaderRefuses, DoorwayToMissingRoomOrSameRoomTwice) {
  const auto rooms =
      std::vector<std::string>{rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 4.2, 8, 0, 3)};
  expect_refused(scene_yaml(rooms, {doorway_yaml(100, 1, 7, 4.1, 1.5)}),
                 {"doorway 100", "room 7", "does not exist"});
  expect_refused(scene_yaml(rooms, {doorway_yaml(100, 2, 2, 4.1, 1.5)}),
                 {"doorway 100", "to itself"});
}

TEST(SceneLoaderRefuses, MissingFieldNamesIt) {
  expect_refused("rooms:\n  - id: 1\n    x_planes: []\n", {"room 1", "room_center"});
  const auto rooms =
      std::vector<std::string>{rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 4.2, 8, 0, 3)};
  expect_refused(scene_yaml(rooms, {"  - {id: 5, room1_id: 1, room2_id: 2}\n"}),
                 {"doorway 5", "door_pos_w"});
}

TEST(SceneLoaderRefuses, NeitherShape) { expect_refused("foo: 1\n", {"neither a RoomsData"}); }

TEST(SceneLoaderRefuses, UnknownDoorState) {
  const auto rooms =
      std::vector<std::string>{rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 4.2, 8, 0, 3)};
  expect_refused(
      scene_yaml(
          rooms,
          {"  - {id: 5, room1_id: 1, room2_id: 2, door_pos_w: {x: 4.1, y: 1}, state: ajar}\n"}),
      {"doorway 5", "ajar"});
}

// Misspelt keys of what the loader reads are refused, with the nearest key; the other fields
// of S-Graphs' messages (another version's) still load.
TEST(SceneLoaderRefuses, MisspeltKeysWithTheNearestKnownOne) {
  const std::string two = test::two_room_scene();
  expect_refused("wall_heigth: 3\n" + two,
                 {"bad.yaml:1:", "unknown key `wall_heigth`", "did you mean `wall_height`?"});
  std::string door = two;
  door.replace(door.find("width: 0.9"), 10, "widht: 1.2");
  expect_refused(door, {"doorway 100", "unknown key `widht`", "did you mean `width`?"});
  std::string name = two;
  name.replace(name.find("name: lobby"), 4, "nmae");
  expect_refused(name, {"bad.yaml:13:", "room 2", "unknown key `nmae`", "`name`"});
  std::string centre = two;
  centre.replace(centre.find("    x_planes:"), 0, "    neighbor_ids: [2]\n");
  expect_refused(centre, {"room 1", "unknown key `neighbor_ids`", "`neighbour_ids`"});
  expect_refused("doorways: []\n" + two.substr(0, two.find("doorways:")) + "doorway: []\n",
                 {"unknown key `doorway`", "did you mean `doorways`?"});
  // Our own doorway list is checked strictly, far from any key or not.
  std::string extra = two;
  extra.replace(extra.find("width: 0.9"), 0, "colour: red, ");
  expect_refused(extra, {"doorway 100", "unknown key `colour`", "the keys here are id"});
}

TEST(SceneLoader, ForeignFieldsOfRoomsAndPlanesStillLoad) {
  std::string two = test::two_room_scene();
  two.replace(two.find("    x_planes:"), 0,
              "    covariance: [0, 0]\n    keyframe_ids: [3]\n    header: {frame_id: map}\n");
  two.replace(two.find("d: -4}"), 6, "d: -4, keyframe_id: 7, plane_points: []}");
  const LoadedScene s = parse_scene("header: {frame_id: map, stamp: {sec: 1}}\n" + two, "t.yaml");
  EXPECT_EQ(s.scene.rooms.size(), 2u);
}

TEST(SceneLoaderRefuses, ControlCharactersAndBadUtf8InRoomNames) {
  const auto named = [](const std::string& name) {
    return scene_yaml({rect_room_yaml(1, 0, 4, 0, 3, name), rect_room_yaml(2, 4.2, 8, 0, 3)}, {});
  };
  expect_refused(named("\"red\\e[31m\""),
                 {"bad.yaml:3:", "room 1", "`name` holds a control character (U+001B"});
  expect_refused(named("\"tab\\there\""), {"bad.yaml:3:", "control character (U+0009"});
  expect_refused(named("\"del\\x7f\""), {"control character (U+007F"});
  expect_refused(named("caf\xe9"), {"bad.yaml:3:", "not valid UTF-8 (byte 0xe9 at offset 3)"});
  expect_refused(named("\xed\xa0\x80surrogate"), {"not valid UTF-8"});
  // Printable UTF-8, quotes and markup are names like any other (escaped where drawn).
  const LoadedScene s = parse_scene(named("\"caf\xc3\xa9 <b> & 'x'\""), "t.yaml");
  EXPECT_EQ(s.scene.rooms[0].name, "caf\xc3\xa9 <b> & 'x'");
}

TEST(SceneLoaderRefuses, MessagesNeverCarryTerminalEscapes) {
  const auto rooms =
      std::vector<std::string>{rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 4.2, 8, 0, 3)};
  try {
    parse_scene(scene_yaml(rooms, {"  - {id: 5, room1_id: 1, room2_id: 2, door_pos_w: {x: 4.1, "
                                   "y: 1}, state: \"\\e[2J\\e[31m\"}\n"}),
                "bad.yaml");
    FAIL();
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\x1b'), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown state '\\x1b[2J\\x1b[31m'"), std::string::npos) << msg;
  }
}

TEST(SceneLoaderRefuses, DuplicateKeysWithTheirLines) {
  std::string room = rect_room_yaml(1, 0, 4, 0, 3, "kitchen");
  room.replace(room.find("    room_length"), 0, "    name: pantry\n");
  expect_refused(scene_yaml({room, rect_room_yaml(2, 4.2, 8, 0, 3)}, {}),
                 {"bad.yaml:4:", "duplicate key `name` (also at line 3)"});
  expect_refused("rooms: []\nrooms: []\n", {"bad.yaml:2:", "duplicate key `rooms`"});
  std::string flow = test::two_room_scene();
  flow.replace(flow.find("width: 0.9"), 10, "width: 0.9, width: 2");
  expect_refused(flow, {"duplicate key `width`"});
}

TEST(SceneLoaderRefuses, DuplicateRoomNamesWithBothLines) {
  expect_refused(
      scene_yaml(
          {rect_room_yaml(1, 0, 4, 0, 3, "kitchen"), rect_room_yaml(2, 4.2, 8, 0, 3, "kitchen")},
          {}),
      {"bad.yaml:12:", "room 2", "duplicate room name 'kitchen' (also room 1 at line 2)"});
  // Unnamed rooms are many.
  EXPECT_NO_THROW(parse_scene(
      scene_yaml({rect_room_yaml(1, 0, 4, 0, 3), rect_room_yaml(2, 4.2, 8, 0, 3)}, {}), "t.yaml"));
}

TEST(SceneLoaderRefuses, SettingsOutOfRangeWithTheirLine) {
  const std::string two = test::two_room_scene();
  expect_refused("wall_height: 1e-300\n" + two,
                 {"bad.yaml:1:", "`wall_height` = 1e-300 m is out of range (0.1, 100) m"});
  expect_refused("# a comment\nwall_height: 100\n" + two, {"bad.yaml:2:", "wall_height"});
  expect_refused("default_door_width: 1e-300\n" + two,
                 {"bad.yaml:1:", "`default_door_width` = 1e-300 m is out of range [0.05, 50] m"});
  std::string door = two;
  door.replace(door.find("width: 0.9"), 10, "width: 1e-300");
  expect_refused(door, {"doorway 100", "width 1e-300 m is out of range [0.05, 50] m"});
  EXPECT_DOUBLE_EQ(parse_scene("wall_height: 3\n" + two, "t.yaml").scene.wall_height, 3.0);
}

TEST(SceneLoaderRefuses, DoorwayFileKeysToo) {
  const std::string rooms =
      test::write_temp("rooms_only2.yaml", "rooms:\n" + rect_room_yaml(1, 0, 4, 0, 3) +
                                               rect_room_yaml(2, 4.2, 8, 0, 3));
  const std::string doors = test::write_temp("doors2.yaml",
                                             "doorways:\n  - {id: 5, room1_id: 1, room2_id: 2, "
                                             "door_pos_w: {x: 4.1, y: 2}, stat: closed}\n");
  try {
    load_scene(rooms, doors);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("doors2.yaml:2: doorway 5: unknown key `stat`"),
              std::string::npos)
        << e.what();
  }
}


const char* kOutline = R"(rooms:
  - id: 1
    name: ell
    contour: [[0, 0], [6, 0], [6, 3], [3, 3], [3, 6], [0, 6]]
    holes: [[[1, 1], [1.5, 1], [1.5, 1.5]]]
  - id: 2
    contour: [[6.2, 0], [9, 0], [9, 3], [6.2, 3]]
    room_center: {position: {x: 7, y: 1}}
)";

TEST(SceneLoader, ReadsRoomsGivenByTheirOutline) {
  const LoadedScene s = parse_scene(kOutline, "outline.yaml");
  ASSERT_EQ(s.scene.rooms.size(), 2u);
  const Room& ell = s.scene.rooms[0];
  EXPECT_TRUE(ell.has_contour());
  EXPECT_FALSE(ell.is_corridor());
  EXPECT_FALSE(ell.center_given);
  ASSERT_EQ(ell.contour.size(), 6u);
  EXPECT_DOUBLE_EQ(ell.contour[3].x, 3.0);
  ASSERT_EQ(ell.holes.size(), 1u);
  EXPECT_EQ(ell.holes[0].size(), 3u);
  EXPECT_TRUE(s.scene.rooms[1].center_given);
  EXPECT_DOUBLE_EQ(s.scene.rooms[1].center.x, 7.0);
}

TEST(SceneLoader, AnOutlineSceneWritesAndReadsBackTheSame) {
  const Scene a = parse_scene(kOutline, "outline.yaml").scene;
  const Scene b = parse_scene(scene_to_yaml(a), "again.yaml").scene;
  ASSERT_EQ(b.rooms.size(), a.rooms.size());
  for (std::size_t k = 0; k < a.rooms.size(); ++k) {
    EXPECT_EQ(b.rooms[k].center_given, a.rooms[k].center_given);
    ASSERT_EQ(b.rooms[k].contour.size(), a.rooms[k].contour.size());
    for (std::size_t v = 0; v < a.rooms[k].contour.size(); ++v) {
      EXPECT_EQ(b.rooms[k].contour[v].x, a.rooms[k].contour[v].x);
      EXPECT_EQ(b.rooms[k].contour[v].y, a.rooms[k].contour[v].y);
    }
    EXPECT_EQ(b.rooms[k].holes.size(), a.rooms[k].holes.size());
  }
}

TEST(SceneLoaderRefuses, OutlinesThatAreNotListsOfCorners) {
  expect_refused("rooms:\n  - id: 1\n    contour: [[0, 0], [1, 0]]\n",
                 {"bad.yaml:3:", "room 1 contour", "fewer than 3"});
  expect_refused("rooms:\n  - id: 1\n    contour: [[0, 0], [1, 0, 2], [1, 1]]\n",
                 {"room 1 contour", "not a pair"});
  expect_refused("rooms:\n  - id: 1\n    contour: [[0, 0], [1, x], [1, 1]]\n",
                 {"room 1 contour corner", "not a number"});
  expect_refused("rooms:\n  - id: 1\n    contour: {x: 1}\n", {"list of [x, y] corners"});
  expect_refused("rooms:\n  - id: 1\n    holes: [[[0, 0], [1, 0], [1, 1]]]\n"
                 "    room_center: {position: {x: 1, y: 1}}\n",
                 {"room 1", "`holes` but no `contour`"});
  expect_refused("rooms:\n  - id: 1\n    contour: [[0, 0], [1, 0], [1, 1]]\n"
                 "    x_planes: [{id: 1, nx: 1, ny: 0, nz: 0, d: 0}, {id: 2, nx: 1, ny: 0, nz: 0, d: -1}]\n",
                 {"both a contour and wall planes"});
}
}  // namespace
}  // namespace snav::sgraph
