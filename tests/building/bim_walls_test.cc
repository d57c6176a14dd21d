#include "snav/building/bim_walls.h"

#include <gtest/gtest.h>

#include "bim_plan_generator.h"
#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

using sgraph::SceneError;

const char* kWall =
    R"({"type": "wall", "TAG": 5, "X-min": 0, "Y-min": 0, "Z-min": 0.1, "X-nor": 0, "Y-nor": 1,)"
    R"( "Length": 2, "thickness": 0.1})";

// The refusal `text` gets, as "element | reason".
std::string refusal(const std::string& text) {
  try {
    parse_wall_plan(text, "plan.json");
  } catch (const SceneError& e) {
    return e.element() + " | " + e.reason();
  }
  return "accepted";
}

std::string json_with(const std::string& from, const std::string& to) {
  std::string s = kWall;
  s.replace(s.find(from), from.size(), to);
  return "[" + s + "]";
}

TEST(BimWalls, ReadsTheGeneratedPlansElements) {
  const testing::Plan plan = testing::base_plan();
  const std::vector<Element> els = parse_bim_json(testing::bim_json(plan), "plan.json");
  ASSERT_EQ(els.size(), testing::elements(plan).size());
  int doors = 0;
  for (const Element& e : els) {
    EXPECT_NEAR(std::hypot(e.normal.x(), e.normal.y()), 1.0, 1e-12);
    if (e.type == Element::Type::Door) {
      ++doors;
      EXPECT_GT(e.thickness, 0);
    }
  }
  EXPECT_EQ(doors, 5);
  const Element& d =
      *std::find_if(els.begin(), els.end(), [](const Element& e) { return e.tag == 103; });
  EXPECT_EQ(d.r1, 2);
  EXPECT_EQ(d.r2, 3);
  EXPECT_EQ(d.label(), "door TAG 103");
}

TEST(BimWalls, NormalisesASlantedNormalAndBuildsTheBox) {
  const auto els = parse_bim_json(
      json_with("\"X-nor\": 0, \"Y-nor\": 1", "\"X-nor\": -1, \"Y-nor\": -0.0568"), "p");
  EXPECT_NEAR(els[0].normal.x(), -1 / std::hypot(1, 0.0568), 1e-12);
  const auto box = parse_bim_json("[" + std::string(kWall) + "]", "p");
  const map::Polygon p = element_box(box[0]);
  EXPECT_NEAR(map::bg::area(p), 0.2, 1e-12);
  const map::Box env = map::bg::return_envelope<map::Box>(p);
  EXPECT_NEAR(env.min_corner().y(), -0.1, 1e-12);  // behind the face, on its -normal side
  EXPECT_NEAR(env.max_corner().x(), 2.0, 1e-12);   // along t = (n_y, -n_x)
  EXPECT_NEAR(element_center(box[0]).y(), -0.05, 1e-12);
}

TEST(BimWalls, ReadsTheCompanionsFacesAndTheCsv) {
  const testing::Plan plan = testing::base_plan();
  const auto faces = parse_bim_json(testing::bim_faces_json(plan), "faces.json");
  int bare = 0;
  for (const Element& e : faces) bare += e.is_face();
  EXPECT_GT(bare, 10);
  bool csv = false;
  const auto rows = parse_wall_plan(testing::is_graphs_csv(plan), "walls.csv", &csv);
  EXPECT_TRUE(csv);
  EXPECT_EQ(rows.size(), 2 * plan.walls.size());
  EXPECT_EQ(rows[1].where.line, 3);
  EXPECT_TRUE(rows[0].is_face());
}

// Editors on Windows open a UTF-8 file with a byte order mark: it is no part of the plan.
TEST(BimWalls, SkipsAByteOrderMarkAtTheStart) {
  const std::string bom = "\xEF\xBB\xBF";
  const testing::Plan plan = testing::base_plan();
  for (const bool as_csv : {false, true}) {
    const std::string text = as_csv ? testing::is_graphs_csv(plan) : testing::bim_json(plan);
    bool csv = !as_csv;
    const std::vector<Element> plain = parse_wall_plan(text, "plan");
    std::vector<Element> marked;
    ASSERT_NO_THROW(marked = parse_wall_plan(bom + text, "plan", &csv)) << "csv " << as_csv;
    EXPECT_EQ(csv, as_csv);
    ASSERT_EQ(marked.size(), plain.size());
    for (std::size_t k = 0; k < plain.size(); ++k) {
      EXPECT_EQ(marked[k].tag, plain[k].tag);
      EXPECT_EQ(marked[k].where.line, plain[k].where.line);
    }
    EXPECT_EQ(
        (as_csv ? parse_is_graphs_csv(bom + text, "p") : parse_bim_json(bom + text, "p")).size(),
        plain.size());
  }
  // One mark only: a second is content, refused.
  EXPECT_NE(refusal(bom + bom + "[" + kWall + "]"), "accepted");
}

TEST(BimWalls, RefusesFilesOfAnotherKind) {
  EXPECT_NE(refusal("rooms:\n  - id: 1\n").find("a scene"), std::string::npos);
  EXPECT_NE(refusal(std::string("\x89PNG\r\n\x1a\n\0\0", 10)).find("binary"), std::string::npos);
  EXPECT_NE(refusal("x,y,z\n1,2,3\n").find("neither"), std::string::npos);
  EXPECT_NE(refusal("TAG,X,Y\n1,2,3\n").find("the header is"), std::string::npos);
  EXPECT_NE(refusal("{\"walls\": []}").find("JSON object"), std::string::npos);
  EXPECT_NE(refusal("").find("empty"), std::string::npos);
  EXPECT_NE(refusal("[]").find("no elements"), std::string::npos);
}

TEST(BimWalls, RefusesBadJsonNamingTheElementAndField) {
  try {
    parse_bim_json("[\n" + std::string(kWall) + ",\n {\"type\": \"wall\",\n \"TAG\": }]", "p.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where().line, 4);  // where the value is missing
    EXPECT_NE(e.reason().find("not valid JSON"), std::string::npos);
  }
  EXPECT_EQ(refusal(json_with(", \"Length\": 2", "")),
            "element 0 (TAG 5) | missing field `Length`");
  try {
    parse_bim_json("[\n" + std::string(kWall) + ",\n\n  {\"type\": \"wall\", \"TAG\": 6}]",
                   "p.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where().line, 4);  // the line the element starts on
    EXPECT_EQ(e.element(), "element 1 (TAG 6)");
  }
  EXPECT_NE(refusal(json_with("\"X-min\": 0", "\"X-min\": 1e400")), "accepted");
  EXPECT_NE(
      refusal(json_with("\"Length\": 2", "\"Length\": \"2\"")).find("`Length` is not a number"),
      std::string::npos);
  EXPECT_NE(
      refusal(json_with("\"X-nor\": 0, \"Y-nor\": 1", "\"X-nor\": 0, \"Y-nor\": 0")).find("zero"),
      std::string::npos);
  EXPECT_NE(refusal(json_with("\"Length\": 2", "\"Length\": -2")).find("not positive"),
            std::string::npos);
  EXPECT_NE(refusal(json_with("\"X-min\": 0", "\"X-min\": 20000")).find("beyond"),
            std::string::npos);
  EXPECT_NE(refusal(json_with("\"TAG\": 5", "\"TAG\": 5.5")).find("`TAG` is not an integer"),
            std::string::npos);
  EXPECT_NE(refusal(json_with("\"type\": \"wall\"", "\"type\": \"window\"")).find("unknown type"),
            std::string::npos);
  EXPECT_NE(
      refusal(json_with("\"type\": \"wall\"", "\"type\": \"door\"")).find("missing field `r1`"),
      std::string::npos);
  EXPECT_NE(refusal("[" + std::string(kWall) + "," + kWall + "]").find("duplicate TAG 5"),
            std::string::npos);
  EXPECT_NE(refusal("[1]").find("element 0 | is not an object"), std::string::npos);
}

// Ids are 64-bit: a whole number beyond that would wrap into another id (a negative room).
TEST(BimWalls, RefusesIdsOutsideInt64) {
  const std::string door =
      R"({"type": "door", "TAG": 7, "X-min": 0, "Y-min": 0, "Z-min": 0,)"
      R"( "X-nor": 0, "Y-nor": 1, "Length": 1, "thickness": 0.2, "r1": 1, "r2": 2})";
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = door;
    s.replace(s.find(from), from.size(), to);
    return "[" + s + "]";
  };
  EXPECT_EQ(refusal(with("\"r1\": 1", "\"r1\": 9223372036854775807")), "accepted");
  EXPECT_NE(refusal(with("\"r1\": 1", "\"r1\": 9223372036854775808"))
                .find("`r1` = 9223372036854775808 is outside the 64-bit ids"),
            std::string::npos);
  EXPECT_NE(refusal(with("\"TAG\": 7", "\"TAG\": 18446744073709551615"))
                .find("`TAG` = 18446744073709551615 is outside"),
            std::string::npos);
  EXPECT_NE(
      refusal(with("\"r2\": 2", "\"r2\": -9223372036854775809")).find("`r2` is not an integer"),
      std::string::npos);  // nlohmann reads it as a float
  EXPECT_EQ(refusal(with("\"r2\": 2", "\"r2\": -9223372036854775808")), "accepted");
}

// nlohmann keeps one of two equal keys; the file means one value, so both are refused.
TEST(BimWalls, RefusesADuplicateKeyInAnElement) {
  EXPECT_EQ(refusal(json_with("\"Length\": 2", "\"Length\": 2, \"Length\": 5")),
            "element 0 | duplicate key `Length`");
  try {
    parse_bim_json("[\n" + std::string(kWall) + ",\n" +
                       json_with("\"TAG\": 5", "\"TAG\": 6, \"TAG\": 6").substr(1),
                   "p.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.element(), "element 1");
  }
}

TEST(BimWalls, RefusesBadCsvRowsWithTheirLine) {
  const std::string head = "TAG,X-min,Y-min,Z-min,X-nor,Y-nor,Length,thickness\n";
  auto csv_refusal = [&](const std::string& rows, int& line) {
    try {
      parse_is_graphs_csv(head + "1,0,0,0,1,0,3,0\n" + rows, "w.csv");
    } catch (const SceneError& e) {
      line = e.where().line;
      return e.element() + " | " + e.reason();
    }
    return std::string("accepted");
  };
  int line = 0;
  EXPECT_NE(csv_refusal("2,0,0,0,1,0,3\n", line).find("7 fields, not 8"), std::string::npos);
  EXPECT_EQ(line, 3);
  EXPECT_NE(csv_refusal("\n2,0,abc,0,1,0,3,0\n", line).find("`Y-min` = 'abc' is not a number"),
            std::string::npos);
  EXPECT_EQ(line, 4);
  EXPECT_NE(csv_refusal("2,0,0,0,1,0,nan,0\n", line).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(csv_refusal("2,0,0,0,1,0,inf,0\n", line).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(csv_refusal("2,0,0,0,0,0,3,0\n", line).find("zero"), std::string::npos);
  EXPECT_NE(csv_refusal("2,0,0,0,1,0,0,0\n", line).find("not positive"), std::string::npos);
  EXPECT_NE(csv_refusal("x2,0,0,0,1,0,3,0\n", line).find("`TAG`"), std::string::npos);
  EXPECT_NE(csv_refusal("1,0,0,0,1,0,3,0\n", line).find("duplicate TAG 1"), std::string::npos);
  EXPECT_EQ(csv_refusal("2,0,5,0,-1,0,3,\n", line), "accepted");  // an empty thickness is 0
  // Ids beyond 64 bits once saturated silently; hex, read by strtod as a number, is refused.
  EXPECT_NE(
      csv_refusal("99999999999999999999,0,0,0,1,0,3,0\n", line).find("outside the 64-bit ids"),
      std::string::npos);
  EXPECT_EQ(csv_refusal("9223372036854775807,0,0,0,1,0,3,0\n", line), "accepted");
  EXPECT_NE(csv_refusal("0x10,0,0,0,1,0,3,0\n", line).find("`TAG` = '0x10' is not an integer"),
            std::string::npos);
  EXPECT_NE(csv_refusal("2,0x10,0,0,1,0,3,0\n", line).find("`X-min` = '0x10' is not a number"),
            std::string::npos);
  EXPECT_NE(csv_refusal("2,0,0,0,1,0,0x1p1,0\n", line).find("is not a number"), std::string::npos);
  EXPECT_EQ(csv_refusal("2,-1.5e-1,.5,0,1,0,3.,0\n", line), "accepted");
  EXPECT_THROW(parse_is_graphs_csv(head, "w.csv"), SceneError);
}

}  // namespace
}  // namespace snav::building
