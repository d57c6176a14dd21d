// Every scene bundled in scenes/ loads and reconstructs; the default scene is the paper's map.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"
#include "test_support.h"

namespace snav {
namespace {

namespace fs = std::filesystem;

struct Bundled {
  std::string scene, doorways;
};

// Scene files under scenes/, each with the doorways file beside it when there is one.
std::vector<Bundled> bundled_scenes() {
  std::vector<Bundled> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(test::source_dir()) / "scenes")) {
    const fs::path p = e.path();
    if (!e.is_regular_file() || (p.extension() != ".yaml" && p.extension() != ".json")) continue;
    if (p.filename() == "doorways.yaml" || p.string().find("/suites/") != std::string::npos)
      continue;
    const fs::path doors = p.parent_path() / "doorways.yaml";
    out.push_back({p.string(), fs::exists(doors) ? doors.string() : ""});
  }
  return out;
}

TEST(BundledScenes, EveryFileLoadsAndReconstructs) {
  const auto scenes = bundled_scenes();
  ASSERT_GE(scenes.size(), 4u);
  for (const Bundled& b : scenes) {
    SCOPED_TRACE(b.scene);
    sgraph::LoadedScene s;
    ASSERT_NO_THROW(s = sgraph::load_scene(b.scene, b.doorways));
    map::GlobalMap m;
    ASSERT_NO_THROW(m = map::GlobalMap::build(s.scene));
    EXPECT_EQ(m.free_space().size(), 1u) << "every bundled building is one connected free space";
    EXPECT_GT(m.doorways().size(), 0u);
  }
}

TEST(BundledScenes, PaperMapIsSeventeenByFifteenWithEightRoomsAndTenDoorways) {
  const auto s = sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml");
  const map::GlobalMap m = map::GlobalMap::build(s.scene);
  EXPECT_EQ(m.rooms().size(), 8u);
  EXPECT_EQ(m.doorways().size(), 10u);
  EXPECT_NEAR(m.bounds().max_corner().x() - m.bounds().min_corner().x(), 17.0, 1e-9);
  EXPECT_NEAR(m.bounds().max_corner().y() - m.bounds().min_corner().y(), 15.0, 1e-9);
  for (const auto& r : s.scene.rooms) EXPECT_FALSE(r.name.empty()) << r.id;
  EXPECT_NE(s.scene.find_room_by_name("kitchen"), nullptr);
  // 10 doorways over 8 connected rooms: 3 independent cycles, so many pairs have several routes.
  EXPECT_EQ(m.doorways().size() - m.rooms().size() + 1, 3u);
}

TEST(BundledScenes, RealisticSceneIsRotatedAndNoisy) {
  const auto s =
      sgraph::load_scene(test::source_dir() + "/scenes/sgraphs_realistic/rooms_echo.yaml",
                         test::source_dir() + "/scenes/sgraphs_realistic/doorways.yaml");
  ASSERT_EQ(s.scene.rooms.size(), 8u);  // the last whole message, not the first partial one
  int tilted = 0, corridors = 0;
  for (const auto& r : s.scene.rooms) {
    corridors += r.is_corridor();
    for (const auto& p : r.x_planes) tilted += std::abs(p.ny) > 0.02;
  }
  EXPECT_GT(tilted, 10);
  EXPECT_EQ(corridors, 1);
}

TEST(BundledScenes, LargeBuildingHasTwoWingsAndFortyRooms) {
  const auto s = sgraph::load_scene(test::source_dir() + "/scenes/large_building.yaml");
  EXPECT_GE(s.scene.rooms.size(), 40u);
  EXPECT_NE(s.scene.find_room_by_name("corridor_a"), nullptr);
  EXPECT_NE(s.scene.find_room_by_name("corridor_b"), nullptr);
}

}  // namespace
}  // namespace snav
