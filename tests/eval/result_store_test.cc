#include "snav/eval/result_store.h"

#include <gtest/gtest.h>

#include <fstream>

#include "snav/sgraph/scene_error.h"
#include "test_support.h"
#include "eval/case_result_support.h"

namespace snav::eval {
namespace {

nlohmann::json record(const std::string& id, int x) {
  return {{"case", id}, {"pass", true}, {"status", "Success"}, {"x", x}};
}

std::string write_lines(const std::string& name, const std::string& text) {
  const std::string path = (test::temp_dir() / name).string();
  std::ofstream(path, std::ios::trunc) << text;
  return path;
}

std::string refusal(const std::string& path) {
  try {
    read_results(path);
  } catch (const sgraph::SceneError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ResultStore, AppendsWholeLinesAndSkipsACutOffOne) {
  const std::string path = (test::temp_dir() / "store.jsonl").string();
  std::remove(path.c_str());
  EXPECT_TRUE(read_results(path).empty());  // a missing file reads as empty
  {
    ResultAppender w(path);
    w.append(test::result_of(record("a", 1)));
    w.append(test::result_of(record("b", 2)));
  }
  {
    ResultAppender w(path);  // reopening appends
    w.append(test::result_of(record("c", 3)));
  }
  std::ofstream(path, std::ios::app) << "{\"case\": \"d\", \"x\"";  // a kill mid-line
  std::size_t skipped = 0;
  const auto r = read_results(path, &skipped);
  EXPECT_EQ(r.size(), 3u);
  EXPECT_EQ(skipped, 1u);
  EXPECT_EQ(r.at("c").figures.at("x"), 3);
  EXPECT_THROW(ResultAppender("/nonexistent/dir/r.jsonl"), std::runtime_error);
}

TEST(ResultStore, RefusesADeeplyNestedLineWithItsLineNumber) {
  // 200,000 brackets once crashed the reader (a recursive parse); now a scan refuses them.
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const std::string path = write_lines(
      "deep.jsonl", record("a", 1).dump() + "\n" + deep + "\n" + record("b", 2).dump() + "\n");
  const std::string why = refusal(path);
  EXPECT_NE(why.find("deep.jsonl:2: result: nests deeper than 32 levels"), std::string::npos)
      << why;
  EXPECT_NE(why.find("fix:"), std::string::npos) << why;
}

TEST(ResultStore, RefusesALineOfTheWrongShape) {
  const std::string a = record("a", 1).dump() + "\n";
  EXPECT_NE(refusal(write_lines("s1.jsonl", a + R"({"case": 5, "pass": true, "status": "x"})"
                                                "\n"))
                .find("s1.jsonl:2: result: `case` is not a string"),
            std::string::npos);
  EXPECT_NE(refusal(write_lines("s2.jsonl", a + R"({"case": "b", "pass": "yes", "status": "x"})"
                                                "\n"))
                .find("`pass` is not true or false"),
            std::string::npos);
  EXPECT_NE(refusal(write_lines("s3.jsonl", R"([1, 2])"
                                            "\n" +
                                                a))
                .find("s3.jsonl:1: result: is not a JSON object"),
            std::string::npos);
  EXPECT_NE(refusal(write_lines("s4.jsonl", a + "not json\n" + a))
                .find("s4.jsonl:2: result: is not JSON"),
            std::string::npos);
  EXPECT_NE(
      refusal(write_lines("s5.jsonl",
                          R"({"case": "b", "pass": true, "status": "x", "media": {"video": 3}})"
                          "\n"))
          .find("`media.video` is not a string"),
      std::string::npos);
  EXPECT_NE(refusal(write_lines("s6.jsonl", R"({"case": "b", "status": "x"})"
                                            "\n"))
                .find("has no `pass`"),
            std::string::npos);
}

TEST(ResultStore, RefusesTwoResultsOfOneCaseAndACountThatIsNot) {
  const std::string a = record("a", 1).dump() + "\n";
  EXPECT_NE(refusal(write_lines("dup.jsonl", a + record("b", 2).dump() + "\n" + a))
                .find("dup.jsonl:3: result: case 'a' is also at line 1"),
            std::string::npos);
  nlohmann::json odd = record("c", 3);
  odd["contacts"] = -1;
  EXPECT_NE(refusal(write_lines("neg.jsonl", odd.dump() + "\n")).find("`contacts` is not a count"),
            std::string::npos);
}

TEST(ResultStore, ACutOffDeepLastLineIsDroppedNotRefused) {
  const std::string path =
      write_lines("cut_deep.jsonl", record("a", 1).dump() + "\n" + std::string(100000, '['));
  std::size_t skipped = 0;
  EXPECT_EQ(read_results(path, &skipped).size(), 1u);
  EXPECT_EQ(skipped, 1u);
}

TEST(ResultStore, RefusesAResultsFileThatIsNotARegularFile) {
  EXPECT_NE(refusal("/dev/zero").find("is not a regular file"), std::string::npos);
  EXPECT_NE(refusal(test::temp_dir().string()).find("is not a regular file"), std::string::npos);
}

}  // namespace
}  // namespace snav::eval
