#include "eval/result_store.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_support.h"

namespace snav::eval {
namespace {

TEST(ResultStore, AppendsWholeLinesAndSkipsACutOffOne) {
  const std::string path = (test::temp_dir() / "store.jsonl").string();
  std::remove(path.c_str());
  EXPECT_TRUE(read_results(path).empty());  // a missing file reads as empty
  {
    ResultAppender w(path);
    w.append({{"case", "a"}, {"x", 1}});
    w.append({{"case", "b"}, {"x", 2}});
  }
  {
    ResultAppender w(path);  // reopening appends
    w.append({{"case", "c"}, {"x", 3}});
  }
  std::ofstream(path, std::ios::app) << "{\"case\": \"d\", \"x\"";  // a kill mid-line
  std::size_t skipped = 0;
  const auto r = read_results(path, &skipped);
  EXPECT_EQ(r.size(), 3u);
  EXPECT_EQ(skipped, 1u);
  EXPECT_EQ(r.at("c").at("x"), 3);
  EXPECT_THROW(ResultAppender("/nonexistent/dir/r.jsonl"), std::runtime_error);
}

}  // namespace
}  // namespace snav::eval
