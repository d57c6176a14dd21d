// Path files of other planners: each format read to the same waypoints, and every way a
// file can be wrong refused with std::invalid_argument (exit 2) naming the file.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "snav/planner/path_file.h"

namespace snav::planner {
namespace {

void expect_points(const PathFile& f, const std::vector<std::pair<double, double>>& want) {
  ASSERT_EQ(f.points.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_DOUBLE_EQ(f.points[k].x(), want[k].first);
    EXPECT_DOUBLE_EQ(f.points[k].y(), want[k].second);
  }
}

std::string refusal(const std::string& text) {
  try {
    parse_path_file(text, "p.txt");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PathFile, EveryFormatReadsTheSameWaypoints) {
  const std::vector<std::pair<double, double>> want = {{1, 3}, {2.5, 3.25}, {4, -3}};
  expect_points(parse_path_file("1,3\n2.5,3.25\n4,-3\n", "a.csv"), want);
  expect_points(parse_path_file("# t,x,y\nt,y,x\n0,3,1\n1,3.25,2.5\n2,-3,4\n", "b.csv"), want);
  expect_points(parse_path_file("1 , 3\n2.5 ;3.25\n4\t-3\n", "c.csv"), want);
  expect_points(parse_path_file("[[1, 3], [2.5, 3.25, 0], [4, -3]]", "d.json"), want);
  expect_points(parse_path_file(R"({"path": [{"x": 1, "y": 3}, {"x": 2.5, "y": 3.25}, {"x": 4, "y": -3}]})", "e.json"), want);
  const PathFile nav2 = parse_path_file(
      "header:\n  frame_id: odom\nposes:\n"
      "- pose:\n    position: {x: 1.0, y: 3.0, z: 0.0}\n"
      "- pose:\n    position: {x: 2.5, y: 3.25, z: 0.0}\n"
      "- pose:\n    position: {x: 4.0, y: -3.0, z: 0.0}\n"
      "- pose:\n    position: {x: 4.0, y: -3.0, z: 0.0}\n---\n"
      "poses:\n- pose:\n    position: {x: 9.0, y: 9.0}\n",
      "f.yaml");
  expect_points(nav2, want);  // the first message, its repeated goal dropped
  EXPECT_EQ(nav2.format, "nav2");
  EXPECT_EQ(nav2.frame_id, "odom");
  EXPECT_EQ(nav2.duplicates, 1);
}

TEST(PathFile, BadFilesAreRefusedNamingTheFileAndTheLine) {
  EXPECT_NE(refusal("").find("p.txt: the file is empty"), std::string::npos);
  EXPECT_NE(refusal("1,3\n2,abc\n").find("p.txt: line 2:"), std::string::npos);
  EXPECT_NE(refusal("a,b\n1,2\n").find("without `x` and `y`"), std::string::npos);
  EXPECT_NE(refusal("[[1, 3], [nan, 2]]").find("not valid JSON"), std::string::npos);
  EXPECT_NE(refusal("[[1e999, 3]]").find("not valid JSON"), std::string::npos);
  EXPECT_NE(refusal("[[1, 3], [2]]").find("waypoint 1"), std::string::npos);
  EXPECT_NE(refusal("{\"poses\": 3}").find("not an array"), std::string::npos);
  EXPECT_NE(refusal("1e300,3\n").find("finite number within 1e6 m"), std::string::npos);
  EXPECT_NE(refusal("poses:\n- pose:\n    position: {x: a, y: 1}\n").find("line"), std::string::npos);
  EXPECT_NE(refusal("poses: [\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(refusal("# nothing but a comment\n").find("no waypoints"), std::string::npos);
}

}  // namespace
}  // namespace snav::planner
