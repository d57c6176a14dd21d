// A room of many corners costs a scene load in proportion to its corners: counted in heap
// allocations, which repeat exactly (the times are in BENCHMARKS.md). Each corner once
// merged the whole document's node set into a map of its own: 2,003 corners took 3.7 s,
// 16,003 over two minutes.
#include <gtest/gtest.h>

#include <string>

#include "allocation_counter.h"
#include "snav/sgraph/scene_loader.h"

namespace snav::sgraph {
namespace {

// A 20 x 20 m room whose south wall is a sawtooth of `teeth` corners, 1 cm high.
std::string sawtooth_scene(int teeth) {
  std::string s = "rooms:\n  - id: 1\n    contour: [[0, 0]";
  for (int i = 1; i <= teeth; ++i)
    s += ", [" + std::to_string(20.0 * i / (teeth + 1)) + (i % 2 ? ", 0.01]" : ", 0]");
  s += ", [20, 20], [0, 20]]\n  - {id: 2, contour: [[20.2, 0], [24, 0], [24, 20], [20.2, 20]]}\n";
  s += "doorways: [{id: 100, room1_id: 1, room2_id: 2, door_pos_w: {x: 20.1, y: 10, z: 0}}]\n";
  return s;
}

TEST(OutlineCost, AllocationsGrowLinearlyWithTheCorners) {
  if (!test::allocations_counted()) GTEST_SKIP() << "the sanitizer owns operator new here";
  std::size_t counts[2] = {0, 0};
  const int teeth[2] = {250, 2000};
  for (int k = 0; k < 2; ++k) {
    const std::string text = sawtooth_scene(teeth[k]);
    counts[k] =
        test::count_allocations([&] {
          const LoadedScene s = parse_scene(text, "saw.yaml");
          ASSERT_EQ(s.scene.rooms[0].contour.size(), static_cast<std::size_t>(teeth[k] + 3));
        }).count;
  }
  // 8 times the corners: at most twice 8 times the allocations (quadratic was about 60).
  EXPECT_LE(counts[1], 16 * counts[0]) << counts[0] << " then " << counts[1];
}

}  // namespace
}  // namespace snav::sgraph
