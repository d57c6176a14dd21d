#include "sgraph/graph_dump_importer.h"

#include <gtest/gtest.h>

#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_loader.h"

namespace snav::sgraph {
namespace {

std::string plane(long id, double nx, double ny, double d) {
  return "- id: " + std::to_string(id) +
         "\n  type: Plane\n  attributes:\n  - name: Geometric_info\n    str_value: ''\n"
         "    fl_value: [" +
         std::to_string(nx) + ", " + std::to_string(ny) + ", 0.0, " + std::to_string(d) + "]\n";
}
std::string node(long id, const std::string& type, double x, double y,
                 const std::string& extra = "") {
  return "- id: " + std::to_string(id) + "\n  type: " + type +
         "\n  attributes:\n  - name: Geometric_info\n"
         "    str_value: ''\n    fl_value: [" +
         std::to_string(x) + ", " + std::to_string(y) + ", 0.0]\n" + extra;
}
std::string edge(long a, long b) {
  return "- origin_node: " + std::to_string(a) + "\n  target_node: " + std::to_string(b) +
         "\n  edge_id: 0\n  attributes: []\n";
}

// Rooms 1 ([0,4]x[0,3]) and 2 ([4.2,8]x[0,3]), doorway 50 between them.
std::string graph(const std::string& door_edges) {
  std::string s = "name: Prior\nnodes:\n";
  s += plane(11, 1, 0, 0) + plane(12, 1, 0, -4) + plane(13, 0, 1, 0) + plane(14, 0, 1, -3);
  s += plane(21, 1, 0, -4.2) + plane(22, 1, 0, -8) + plane(23, 0, 1, 0) + plane(24, 0, 1, -3);
  s += node(1, "Finite Room", 2, 1.5, "  - name: name\n    str_value: kitchen\n    fl_value: []\n");
  s += node(2, "Finite Room", 6.1, 1.5);
  s += node(50, "Doorway", 4.1, 1.5, "  - name: width\n    str_value: ''\n    fl_value: [1.2]\n");
  s += node(90, "Floor", 4, 1.5);
  s += "edges:\n";
  for (long p : {11, 12, 13, 14}) s += edge(1, p);
  for (long p : {21, 22, 23, 24}) s += edge(p, 2);  // direction is not kept by S-Graphs
  return s + door_edges;
}

TEST(GraphDumpImporter, BuildsRoomsPlanesAndDoorways) {
  const LoadedScene s = parse_scene(graph(edge(50, 1) + edge(2, 50)), "graph.yaml");
  ASSERT_EQ(s.scene.rooms.size(), 2u);
  const Room& k = *s.scene.find_room(1);
  EXPECT_EQ(k.name, "kitchen");
  EXPECT_EQ(k.x_planes.size(), 2u);
  EXPECT_EQ(k.y_planes.size(), 2u);
  EXPECT_DOUBLE_EQ(k.center.x, 2.0);
  ASSERT_EQ(s.scene.doorways.size(), 1u);
  const Doorway& d = s.scene.doorways[0];
  EXPECT_DOUBLE_EQ(d.width, 1.2);
  EXPECT_TRUE((d.room1_id == 1 && d.room2_id == 2) || (d.room1_id == 2 && d.room2_id == 1));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("Floor"), std::string::npos);
}

TEST(GraphDumpImporter, RefusesDoorwayWithoutTwoRooms) {
  try {
    parse_scene(graph(edge(50, 1)), "graph.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("doorway 50"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("needs exactly 2"), std::string::npos) << e.what();
  }
}

TEST(GraphDumpImporter, RefusesShortGeometricInfo) {
  std::string g = graph(edge(50, 1) + edge(2, 50));
  g.replace(g.find("[2.000000, 1.500000, 0.0]"), 25, "[2.0]");
  EXPECT_THROW(parse_scene(g, "graph.yaml"), SceneError);
}

TEST(GraphDumpImporter, RefusesDuplicateNodeIds) {
  std::string g = graph(edge(50, 1) + edge(2, 50));
  g.replace(g.find("- id: 90"), 8, "- id: 50");
  g.replace(g.find("type: Floor"), 11, "type: Doorway");
  EXPECT_THROW(parse_scene(g, "graph.yaml"), SceneError);
}

TEST(GraphDumpImporter, RefusesControlCharactersInRoomNamesAndDuplicateNames) {
  std::string g = graph(edge(50, 1) + edge(2, 50));
  std::string bad = g;
  bad.replace(bad.find("str_value: kitchen"), 18, "str_value: \"kit\\e[0mchen\"");
  try {
    parse_scene(bad, "graph.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("room 1: `str_value` holds a control character"),
              std::string::npos)
        << e.what();
  }
  std::string twice = g;
  const std::string room2 = "- id: 2\n  type: Finite Room\n  attributes:\n";
  twice.insert(twice.find(room2) + room2.size(),
               "  - name: name\n    str_value: kitchen\n    fl_value: []\n");
  try {
    parse_scene(twice, "graph.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate room name 'kitchen'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace snav::sgraph
