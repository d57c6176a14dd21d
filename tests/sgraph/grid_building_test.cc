#include "snav/sgraph/grid_building.h"

#include <gtest/gtest.h>

#include <numeric>
#include <set>

#include "snav/map/global_map.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sgraph/scene_writer.h"

namespace snav::sgraph {
namespace {

GridBuildingSpec spec(int rows, int cols, std::uint32_t seed) {
  GridBuildingSpec g;
  g.rows = rows;
  g.cols = cols;
  g.seed = seed;
  return g;
}

// Rooms joined by the doorways: the spanning tree makes one piece.
int pieces(const Scene& s) {
  std::vector<int> parent(s.rooms.size() + 1);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const Doorway& d : s.doorways) parent[find(int(d.room1_id))] = find(int(d.room2_id));
  std::set<int> roots;
  for (const Room& r : s.rooms) roots.insert(find(int(r.id)));
  return static_cast<int>(roots.size());
}

TEST(GridBuilding, ASpanningTreeOfDoorwaysAndAShareOfTheRest) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    GridBuildingSpec g = spec(6, 7, seed);
    g.extra_doorways = 0;
    const Scene tree = make_grid_building(g);
    EXPECT_EQ(tree.rooms.size(), 42u);
    EXPECT_EQ(tree.doorways.size(), 41u);  // a tree: rooms - 1
    EXPECT_EQ(pieces(tree), 1);
    g.extra_doorways = 1;
    EXPECT_EQ(make_grid_building(g).doorways.size(), std::size_t(6 * 6 + 5 * 7));  // every wall
    g.extra_doorways = 0.3;
    const Scene some = make_grid_building(g);
    EXPECT_GT(some.doorways.size(), 41u);
    EXPECT_LT(some.doorways.size(), 71u);
  }
}

TEST(GridBuilding, ReproducibleFromItsSeed) {
  const std::string a = scene_to_yaml(make_grid_building(spec(5, 5, 9)));
  EXPECT_EQ(a, scene_to_yaml(make_grid_building(spec(5, 5, 9))));
  EXPECT_NE(a, scene_to_yaml(make_grid_building(spec(5, 5, 10))));
}

TEST(GridBuilding, EveryDoorwaySitsInItsWallAndTheMapBuilds) {
  for (bool centred : {false, true}) {
    GridBuildingSpec g = spec(4, 5, 4);
    g.centred_doors = centred;
    g.wall = 0.2;
    const Scene s = make_grid_building(g);
    const map::GlobalMap m = map::GlobalMap::build(s);
    EXPECT_EQ(m.rooms().size(), 20u);
    EXPECT_EQ(m.free_space().size(), 1u) << "one connected free space";
    for (const map::DoorwayPassage& d : m.doorways()) EXPECT_NEAR(d.depth, 0.2, 1e-9);
  }
}

TEST(GridBuilding, RefusesWhatCannotBeBuilt) {
  GridBuildingSpec g = spec(1, 1, 1);
  EXPECT_THROW(g.validate(), std::invalid_argument);  // one room
  g = spec(3, 300, 1);
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g = spec(3, 3, 1);
  g.room_width = 0.5;  // narrower than a doorway
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g = spec(3, 3, 1);
  g.extra_doorways = 1.5;
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g = spec(3, 3, 1);
  g.wall = 0;
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g = spec(3, 3, 1);
  g.door_width = 1e-300;  // a scene the loader would refuse
  EXPECT_THROW(g.validate(), std::invalid_argument);
}

TEST(SceneWriter, WhatItWritesLoadsAsTheSameScene) {
  Scene s = make_grid_building(spec(3, 4, 5));
  s.rooms[1].name = "a \"quoted\" name";
  s.rooms[2].name = "back \\ slash, caf\xc3\xa9 & <b>";
  s.doorways[2].state = DoorState::Closed;
  const Scene back = parse_scene(scene_to_yaml(s, "two lines\nof comment"), "w.yaml").scene;
  ASSERT_EQ(back.rooms.size(), s.rooms.size());
  ASSERT_EQ(back.doorways.size(), s.doorways.size());
  for (std::size_t k = 0; k < s.rooms.size(); ++k) {
    const Room &a = s.rooms[k], &b = back.rooms[k];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.neighbour_ids, b.neighbour_ids);
    EXPECT_EQ(a.center.x, b.center.x);  // shortest round-trip text: exact
    ASSERT_EQ(a.x_planes.size(), b.x_planes.size());
    for (std::size_t p = 0; p < a.x_planes.size(); ++p) {
      EXPECT_EQ(a.x_planes[p].d, b.x_planes[p].d);
      EXPECT_EQ(a.x_planes[p].nx, b.x_planes[p].nx);
    }
  }
  for (std::size_t k = 0; k < s.doorways.size(); ++k) {
    EXPECT_EQ(s.doorways[k].pos.x, back.doorways[k].pos.x);
    EXPECT_EQ(s.doorways[k].width, back.doorways[k].width);
    EXPECT_EQ(s.doorways[k].state, back.doorways[k].state);
  }
}

TEST(SceneWriter, ANameWithAControlCharacterIsWrittenButRefusedOnLoad) {
  Scene s = make_grid_building(spec(2, 2, 5));
  s.rooms[1].name = "tab\there";
  const std::string text = scene_to_yaml(s, "");
  EXPECT_NE(text.find("\"tab\\x09here\""), std::string::npos);  // valid YAML all the same
  EXPECT_THROW(parse_scene(text, "w.yaml"), SceneError);
}

}  // namespace
}  // namespace snav::sgraph
