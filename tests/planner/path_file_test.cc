// Path files of other planners: each format read to the same waypoints, and every way a
// file can be wrong refused with std::invalid_argument (exit 2) naming the file.
#include "snav/planner/path_file.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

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
  expect_points(
      parse_path_file(R"({"path": [{"x": 1, "y": 3}, {"x": 2.5, "y": 3.25}, {"x": 4, "y": -3}]})",
                      "e.json"),
      want);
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
  EXPECT_NE(refusal("[[1e999, 3]]").find("a number out of range"), std::string::npos);
  EXPECT_NE(refusal("[[1, 3], [2]]").find("waypoint 1"), std::string::npos);
  EXPECT_NE(refusal("{\"poses\": 3}").find("not an array"), std::string::npos);
  EXPECT_NE(refusal("1e300,3\n").find("finite number within 1e6 m"), std::string::npos);
  EXPECT_NE(refusal("poses:\n- pose:\n    position: {x: a, y: 1}\n").find("line"),
            std::string::npos);
  EXPECT_NE(refusal("poses: [\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(refusal("# nothing but a comment\n").find("no waypoints"), std::string::npos);
}

TEST(PathFile, CommentsAfterTheFieldsAndAByteOrderMarkAreRead) {
  const std::vector<std::pair<double, double>> want = {{1, 3}, {4, 3}};
  expect_points(parse_path_file("1,3 # the start\n4,3\t# the goal\n", "a.csv"), want);
  expect_points(parse_path_file("x,y # metres\n1,3\n4,3\n", "b.csv"), want);
  // Editors on Windows begin UTF-8 with a byte order mark: once read as a bad header.
  expect_points(parse_path_file("\xEF\xBB\xBF"
                                "1,3\n4,3\n",
                                "c.csv"),
                want);
  expect_points(parse_path_file("\xEF\xBB\xBF"
                                "x,y\n1,3\n4,3\n",
                                "d.csv"),
                want);
  expect_points(parse_path_file("\xEF\xBB\xBF[[1, 3], [4, 3]]", "e.json"), want);
  expect_points(parse_path_file("\xEF\xBB\xBFposes:\n- pose: {position: {x: 1, y: 3}}\n"
                                "- pose: {position: {x: 4, y: 3}}\n",
                                "f.yaml"),
                want);
  EXPECT_NE(refusal("\xFF\xFE"
                    "1")
                .find("UTF-16 text"),
            std::string::npos);
}

TEST(PathFile, OnlyDecimalNumbersAreCoordinates) {
  // strtod reads all of these; none is a coordinate a planner writes.
  for (const char* bad : {"0x10", "0X1p3", "inf", "nan", "infinity", "1e5f", "1..2"}) {
    const std::string text = std::string("1,3\n") + bad + ",3\n";
    const std::string why = refusal(text);
    EXPECT_NE(why.find("p.txt: line 2:"), std::string::npos) << bad << ": " << why;
  }
  EXPECT_NE(refusal("1,3\n0x10,3\n").find("'0x10' is not a decimal number"), std::string::npos);
  EXPECT_NE(refusal("0x10,3\n4,3\n").find("line 1: '0x10' is not a decimal number"),
            std::string::npos);  // not taken for a header
  EXPECT_NE(refusal("poses:\n- pose: {position: {x: 0x10, y: 3}}\n")
                .find("line 2: a position that is not a number ('0x10')"),
            std::string::npos);
  EXPECT_NE(refusal("poses:\n- pose: {position: {x: .inf, y: 3}}\n").find("not a number"),
            std::string::npos);
  expect_points(parse_path_file("+1.5,-.5\n2.,3e0\n-4E-1,+0.0\n", "g.csv"),
                {{1.5, -0.5}, {2, 3}, {-0.4, 0}});
  // Beyond the double range: out of range, in every format.
  EXPECT_NE(refusal("1e999,3\n").find("finite number within 1e6 m"), std::string::npos);
  EXPECT_NE(refusal("poses:\n- position: {x: 1e999, y: 3}\n").find("finite number within 1e6"),
            std::string::npos);
  EXPECT_NE(refusal("[[1, 3], [-1e400, 3]]").find("a number out of range"), std::string::npos);
  EXPECT_NE(refusal("[[1, 3], [1e7, 3]]").find("waypoint 1: a coordinate is not a finite number"),
            std::string::npos);
}

TEST(PathFile, AKeyOrAListGivenTwiceIsRefused) {
  EXPECT_NE(refusal(R"([{"x": 1, "y": 3}, {"x": 4, "y": 3, "x": 5}])")
                .find("waypoint 1: duplicate key `x`"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"path": [[1, 3]], "path": [[4, 3]]})").find("duplicate key `path`"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"path": [[1, 3], [4, 3]], "waypoints": [[1, 3], [2, 3]]})")
                .find("more than one of `poses`, `path` and `waypoints`"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"poses": [], "path": [[4, 3]]})").find("more than one of"),
            std::string::npos);
  EXPECT_NE(refusal("poses:\n- pose:\n    position: {x: 1, y: 3, x: 2}\n")
                .find("line 3: duplicate key `x`"),
            std::string::npos);
  EXPECT_NE(refusal("poses: []\nposes: []\n").find("duplicate key `poses`"), std::string::npos);
  // A key nothing reads may repeat in a Nav2 echo, as yaml-cpp let it.
  expect_points(
      parse_path_file("poses:\n- pose: {position: {x: 1, y: 3}, orientation: {w: 1, w: 1}}\n",
                      "h.yaml"),
      {{1, 3}});
}

TEST(PathFile, EveryJsonShapeAndItsRefusals) {
  const std::vector<std::pair<double, double>> want = {{1, 3}, {4, 3}};
  expect_points(parse_path_file(R"({"waypoints": [{"position": {"x": 1, "y": 3}}, [4, 3]]})", "a"),
                want);
  const PathFile nav2 = parse_path_file(
      R"({"header": {"frame_id": "odom", "stamp": {"sec": 1}}, "poses": [)"
      R"({"header": {"frame_id": "x"}, "pose": {"position": {"x": 1, "y": 3, "z": 0},)"
      R"( "orientation": {"w": 1}}}, {"pose": {"position": {"x": 4, "y": 3}}}]})",
      "b");
  expect_points(nav2, want);
  EXPECT_EQ(nav2.frame_id, "odom");
  // Where `pose` is an object it is the place read, as Nav2 writes it.
  expect_points(parse_path_file(R"([{"x": 9, "y": 9, "pose": {"x": 1, "y": 3}}, [4, 3]])", "c"),
                want);
  expect_points(parse_path_file(R"([{"x": 1, "y": 3, "pose": 7}, [4, 3, {"any": [1]}]])", "d"),
                want);
  EXPECT_NE(refusal(R"([{"pose": {"position": {"x": 1}}}])").find("waypoint 0: has no x and y"),
            std::string::npos);
  EXPECT_NE(refusal(R"([{"x": "1", "y": 3}])").find("waypoint 0: is not a number"),
            std::string::npos);
  EXPECT_NE(refusal(R"([[1, 3], [[4], 3]])").find("waypoint 1: is not a number"),
            std::string::npos);
  EXPECT_NE(refusal(R"([[1, 3], 4])").find("waypoint 1: is neither [x, y] nor an object"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"path": {"x": 1}})").find("not an array"), std::string::npos);
  EXPECT_NE(refusal(R"({"route": [[1, 3]]})").find("without `poses`, `path` or `waypoints`"),
            std::string::npos);
  EXPECT_NE(refusal(R"([[1, 3], [4, 3)").find("not valid JSON"), std::string::npos);
  EXPECT_NE(refusal("[[1, 3, " + std::string(100, '[') + std::string(100, ']') + "]]")
                .find("nested deeper than 64"),
            std::string::npos);
}

TEST(PathFile, Nav2EchoShapesAndItsRefusals) {
  // A bare position, and a first message followed by one cut off (not read).
  expect_points(parse_path_file("poses:\n- position: {x: 1, y: 3}\n- position: {x: 4, y: 3}\n"
                                "---\nposes:\n- pose: {position: {x: 5, y: [\n",
                                "a.yaml"),
                {{1, 3}, {4, 3}});
  // Documents without poses are skipped; the first with them is read.
  expect_points(parse_path_file("just text\n---\n[1, 2]\n---\nheader: {frame_id: map}\n---\n"
                                "poses:\n- pose: {position: {x: 1, y: 3}}\n",
                                "b.yaml"),
                {{1, 3}});
  EXPECT_NE(refusal("poses:\n- pose: {position: &p {x: 1, y: 3}}\n- pose: {position: *p}\n")
                .find("line 3: an alias"),
            std::string::npos);
  EXPECT_NE(refusal("poses: 3\n").find("line 1: `poses` is no list"), std::string::npos);
  EXPECT_NE(refusal("poses:\n- 3\n").find("line 2: a pose without pose.position.x and .y"),
            std::string::npos);
  EXPECT_NE(refusal("poses:\n- pose: {orientation: {w: 1}}\n").find("line 2: a pose without"),
            std::string::npos);
  // `pose` given but not a map: its position is not read from beside it.
  EXPECT_NE(refusal("poses:\n- {pose: 1, position: {x: 1, y: 3}}\n").find("a pose without"),
            std::string::npos);
  EXPECT_NE(refusal("poses:\n- pose: {position: {x: [1], y: 3}}\n").find("not a number"),
            std::string::npos);
  EXPECT_NE(refusal("poses:\n- pose: {position: {x: , y: 3}}\n").find("not a number (empty)"),
            std::string::npos);
  EXPECT_NE(refusal("header: {frame_id: map}\n# poses: none\n").find("no document with `poses`"),
            std::string::npos);
}

}  // namespace
}  // namespace snav::planner
