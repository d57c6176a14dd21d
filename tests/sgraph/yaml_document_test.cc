#include "sgraph/yaml_document.h"

#include <gtest/gtest.h>

#include "sgraph/scene_error.h"

namespace snav::sgraph {
namespace {

TEST(YamlDocument, SingleDocumentNeedsNoTerminator) {
  const YamlDocument d = parse_last_document("a: 1\n", "f.yaml");
  EXPECT_EQ(d.root["a"].as<int>(), 1);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(YamlDocument, LeadingSeparatorIsADocumentStart) {
  const YamlDocument d = parse_last_document("---\na: 2\n", "f.yaml");
  EXPECT_EQ(d.root["a"].as<int>(), 2);
  EXPECT_EQ(d.line_offset, 1);
}

TEST(YamlDocument, LastTerminatedMessageWins) {
  const YamlDocument d = parse_last_document("a: 1\n---\na: 2\n---\n", "f.yaml");
  EXPECT_EQ(d.root["a"].as<int>(), 2);
  EXPECT_EQ(d.line_of(d.root["a"]), 3);
}

TEST(YamlDocument, EmptyFileIsRefused) {
  EXPECT_THROW(parse_last_document("# only a comment\n\n", "f.yaml"), SceneError);
}

TEST(YamlDocument, ScalarTopLevelIsRefused) {
  EXPECT_THROW(parse_last_document("42\n", "f.yaml"), SceneError);
}

}  // namespace
}  // namespace snav::sgraph
