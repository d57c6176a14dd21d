#include "snav/sgraph/yaml_document.h"

#include <gtest/gtest.h>

#include "snav/sgraph/scene_error.h"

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

std::string refusal(const std::string& text) {
  try {
    parse_last_document(text, "f.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(YamlDocument, DuplicateKeysAnywhereAreRefusedWithBothLines) {
  EXPECT_EQ(refusal("a: 1\nb: 2\na: 3\n"),
            "f.yaml:3: duplicate key `a` (also at line 1): only the first would be read (fix: "
            "keep one of them)");
  EXPECT_NE(refusal("x:\n  - {m: 1, m: 2}\n").find("f.yaml:2: duplicate key `m`"),
            std::string::npos);
  EXPECT_NE(refusal("x: [[{k: 1}], [{q: 1, q: 1}]]\n").find("duplicate key `q`"),
            std::string::npos);
  // In a later message of a stream, lines count from the top of the file.
  EXPECT_NE(
      refusal("a: 1\n---\nb: 1\nb: 2\n---\n").find("f.yaml:4: duplicate key `b` (also at line 3)"),
      std::string::npos);
  EXPECT_EQ(refusal("a: {k: 1}\nb: {k: 1}\n"), "accepted");  // one key in two maps
}

TEST(YamlDocument, AliasesAreWalkedOnceAndCyclesEnd) {
  // Each level doubles the aliases: walked naively, 2^40 visits.
  std::string bomb = "l0: &l0 [{a: 1}]\n";
  for (int k = 1; k <= 40; ++k)
    bomb += "l" + std::to_string(k) + ": &l" + std::to_string(k) + " [*l" + std::to_string(k - 1) +
            ", *l" + std::to_string(k - 1) + "]\n";
  EXPECT_EQ(refusal(bomb), "accepted");
  EXPECT_EQ(refusal("a: &x [*x]\n"), "accepted");
  EXPECT_NE(refusal("a: &x [{k: 1, k: 2}]\nb: *x\n").find("duplicate key `k`"), std::string::npos);
}

TEST(YamlDocument, EditDistanceCountsASwapAsOne) {
  EXPECT_EQ(edit_distance("bounds", "bounds"), 0u);
  EXPECT_EQ(edit_distance("bonds", "bounds"), 1u);
  EXPECT_EQ(edit_distance("mdoe", "mode"), 1u);
  EXPECT_EQ(edit_distance("expct", "expect"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(YamlDocument, CheckKeysRefusesOrLetsForeignFieldsThrough) {
  const YamlDocument d = parse_last_document("m: {mdoe: 1, covariance: 2}\n", "f.yaml");
  try {
    check_keys(d, d.root["m"], "case 'a'", {"mode", "modes", "id"});
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f.yaml:1: case 'a': unknown key `mdoe` (fix: did you mean `mode`?)");
  }
  // Only near misses are refused in a ROS message; a foreign field passes.
  const YamlDocument f = parse_last_document("m: {covariance: 2, idd: 3}\n", "f.yaml");
  EXPECT_NO_THROW(check_keys(f, f.root["m"], "room 1", {"id", "name"}, UnknownKeys::RefuseTypos));
  const YamlDocument t = parse_last_document("m: {nmae: x}\n", "f.yaml");
  EXPECT_THROW(check_keys(t, t.root["m"], "room 1", {"id", "name"}, UnknownKeys::RefuseTypos),
               SceneError);
}

TEST(SceneError, ControlCharactersAndBadBytesArePrintedEscaped) {
  const SceneError e({"f\x1b[2J.yaml", 3}, "room 1", "name 'a\x07\x9b\xff' is bad");
  EXPECT_EQ(std::string(e.what()), "f\\x1b[2J.yaml:3: room 1: name 'a\\x07\\x9b\\xff' is bad");
  const SceneError ok({"f.yaml", 1}, "", "caf\xc3\xa9");  // UTF-8 stays as it is
  EXPECT_EQ(std::string(ok.what()), "f.yaml:1: caf\xc3\xa9");
}

}  // namespace
}  // namespace snav::sgraph
