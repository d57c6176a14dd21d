// Reading a path file costs memory in proportion to its size, not tens of times the file: counted
// in heap allocations and live bytes, which repeat exactly (the times are in BENCHMARKS.md). A 15
// MB Nav2 echo once took 1.16 GB as a yaml-cpp node tree.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "allocation_counter.h"
#include "snav/planner/path_file.h"

namespace snav::planner {
namespace {

// `n` poses as `ros2 topic echo --once /plan` prints them, or as JSON, or as CSV.
std::string path_text(int n, const std::string& format) {
  std::string s = format == "nav2"   ? "header:\n  frame_id: map\nposes:\n"
                  : format == "json" ? "{\"header\": {\"frame_id\": \"map\"}, \"poses\": ["
                                     : "x,y\n";
  char b[400];
  for (int k = 0; k < n; ++k) {
    const double x = 0.5 + 0.001 * k, y = 3 + 0.0001 * k;
    if (format == "nav2")
      std::snprintf(b, sizeof b,
                    "- header:\n    stamp:\n      sec: 1700000000\n      nanosec: 1\n"
                    "    frame_id: map\n  pose:\n    position:\n      x: %.9f\n      y: %.9f\n"
                    "      z: 0.0\n    orientation:\n      x: 0.0\n      y: 0.0\n      z: 0.0\n"
                    "      w: 1.0\n",
                    x, y);
    else if (format == "json")
      std::snprintf(b, sizeof b,
                    "%s{\"header\": {\"frame_id\": \"map\"}, \"pose\": {\"position\": {\"x\": "
                    "%.9f, \"y\": %.9f, \"z\": 0.0}, \"orientation\": {\"x\": 0.0, \"y\": 0.0, "
                    "\"z\": 0.0, \"w\": 1.0}}}",
                    k ? ", " : "", x, y);
    else
      std::snprintf(b, sizeof b, "%.9f,%.9f\n", x, y);
    s += b;
  }
  if (format == "json") s += "]}\n";
  return s;
}

class PathFileCost : public ::testing::TestWithParam<const char*> {};

TEST_P(PathFileCost, MemoryAndAllocationsFollowTheWaypoints) {
  if (!test::allocations_counted()) GTEST_SKIP() << "the sanitizer owns operator new here";
  const std::string format = GetParam();
  test::Allocations a[2];
  std::size_t bytes[2] = {0, 0};
  const int n[2] = {1000, 8000};
  for (int k = 0; k < 2; ++k) {
    const std::string text = path_text(n[k], format);
    bytes[k] = text.size();
    a[k] = test::count_allocations([&] {
      const PathFile f = parse_path_file(text, "p");
      ASSERT_EQ(f.points.size(), static_cast<std::size_t>(n[k]));
    });
  }
  // At most twice the file's bytes (a node tree took 70 to 80 times them; yaml-cpp's
  // scanner keeps a marker per block of YAML, about the text's size), and 8 times the
  // waypoints at most twice 8 times the allocations.
  EXPECT_LT(a[1].peak_bytes, 2 * bytes[1]) << "peak " << a[1].peak_bytes << " B";
  EXPECT_LE(a[1].count, 16 * a[0].count) << a[0].count << " then " << a[1].count;
}

INSTANTIATE_TEST_SUITE_P(Formats, PathFileCost, ::testing::Values("nav2", "json", "csv"));

}  // namespace
}  // namespace snav::planner
