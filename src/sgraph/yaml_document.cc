#include "sgraph/yaml_document.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "sgraph/scene_error.h"

namespace snav::sgraph {

int YamlDocument::line_of(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  return mark.line < 0 ? 0 : line_offset + mark.line + 1;
}

namespace {

struct Chunk {
  std::string text;
  int first_line = 0;       // 0-based
  bool terminated = false;  // followed by a `---` line
  bool blank = true;
};

bool is_separator(const std::string& line) {
  std::string s = line;
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
  return s == "---";
}

std::vector<Chunk> split_stream(const std::string& text) {
  std::vector<Chunk> chunks(1);
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (is_separator(line)) {
      chunks.back().terminated = true;
      chunks.emplace_back();
      chunks.back().first_line = n + 1;
    } else {
      chunks.back().text += line;
      chunks.back().text += '\n';
      const bool comment_or_space =
          line.find_first_not_of(" \t\r") == std::string::npos || line.front() == '#';
      if (!comment_or_space) chunks.back().blank = false;
    }
    ++n;
  }
  return chunks;
}

YAML::Node parse_chunk(const Chunk& chunk, const std::string& file) {
  try {
    return YAML::Load(chunk.text);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line < 0 ? 0 : chunk.first_line + e.mark.line + 1;
    throw SceneError({file, line}, "", "unparseable YAML/JSON: " + e.msg,
                     "correct the syntax at that line");
  }
}

}  // namespace

YamlDocument parse_last_document(const std::string& text, const std::string& file) {
  std::vector<Chunk> chunks = split_stream(text);
  std::vector<const Chunk*> messages;
  for (const Chunk& c : chunks)
    if (!c.blank) messages.push_back(&c);
  if (messages.empty())
    throw SceneError({file, 0}, "", "the file holds no YAML or JSON document",
                     "give a RoomsData-shaped scene or a Graph dump");

  YamlDocument doc;
  doc.file = file;
  const Chunk* chosen = messages.back();
  if (messages.size() > 1 && !chosen->terminated) {
    doc.warnings.push_back(file + ":" + std::to_string(chosen->first_line + 1) +
                           ": last message has no closing '---' (cut off); using the one before");
    chosen = messages[messages.size() - 2];
  }
  doc.root = parse_chunk(*chosen, file);
  doc.line_offset = chosen->first_line;
  if (!doc.root.IsMap())
    throw SceneError({file, chosen->first_line + 1}, "", "the document is not a YAML/JSON map",
                     "the top level must hold `rooms:` (RoomsData) or `nodes:` (Graph)");
  return doc;
}

YamlDocument read_last_document(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError({file, 0}, "", "cannot open the file", "check the path");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError({file, 0}, "", "cannot read the file", "check the file");
  return parse_last_document(text.str(), file);
}

namespace {
[[noreturn]] void fail(const YamlDocument& doc, const YAML::Node& node, const std::string& element,
                       const std::string& reason, const std::string& fix) {
  throw SceneError(doc.where(node), element, reason, fix);
}

YAML::Node required_field(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                          const std::string& element) {
  if (!parent.IsMap())
    fail(doc, parent, element, "expected a map", "write it as `key: value` fields");
  YAML::Node v = parent[key];
  if (!v || v.IsNull())
    fail(doc, parent, element, "missing field `" + key + "`", "add `" + key + ":`");
  return v;
}

double to_number(const YamlDocument& doc, const YAML::Node& v, const std::string& key,
                 const std::string& element) {
  if (!v.IsScalar()) fail(doc, v, element, "`" + key + "` must be a number", "give a number");
  double x = 0;
  try {
    x = v.as<double>();
  } catch (const YAML::Exception&) {
    fail(doc, v, element, "`" + key + "` is not a number: '" + v.Scalar() + "'", "give a number");
  }
  if (!std::isfinite(x))
    fail(doc, v, element, "`" + key + "` is not finite (" + v.Scalar() + ")",
         "give a finite number");
  if (std::abs(x) > kMaxCoordinate)
    fail(doc, v, element, "`" + key + "` = " + v.Scalar() + " is implausibly large",
         "lengths are metres; keep them within " + std::to_string(int(kMaxCoordinate)) + " m");
  return x;
}
}  // namespace

double read_number(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                   const std::string& element) {
  return to_number(doc, required_field(doc, parent, key, element), key, element);
}

double read_number_or(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                      const std::string& element, double fallback) {
  if (!parent.IsMap() || !parent[key] || parent[key].IsNull()) return fallback;
  return to_number(doc, parent[key], key, element);
}

long long read_integer_or(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                          const std::string& element, long long fallback, long long min,
                          long long max) {
  if (!parent.IsMap() || !parent[key] || parent[key].IsNull()) return fallback;
  const YAML::Node v = parent[key];
  long long x = 0;
  bool ok = v.IsScalar();
  if (ok) {
    try {
      x = v.as<long long>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || x < min || x > max)
    fail(doc, v, element,
         "`" + key + "` must be an integer in [" + std::to_string(min) + ", " +
             std::to_string(max) + "], not '" + (v.IsScalar() ? v.Scalar() : "a non-scalar") + "'",
         "give a whole number in that range");
  return x;
}

Id read_id(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
           const std::string& element) {
  YAML::Node v = required_field(doc, parent, key, element);
  if (!v.IsScalar())
    fail(doc, v, element, "`" + key + "` must be an integer id", "give an integer");
  try {
    return v.as<Id>();
  } catch (const YAML::Exception&) {
    fail(doc, v, element, "`" + key + "` is not an integer id: '" + v.Scalar() + "'",
         "give an integer");
  }
}

std::string read_string_or(const YamlDocument& doc, const YAML::Node& parent,
                           const std::string& key, const std::string& element,
                           const std::string& fallback) {
  if (!parent.IsMap() || !parent[key] || parent[key].IsNull()) return fallback;
  if (!parent[key].IsScalar())
    fail(doc, parent[key], element, "`" + key + "` must be a string", "give a string");
  return parent[key].Scalar();
}

Vec2 read_xy(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
             const std::string& element) {
  YAML::Node v = required_field(doc, parent, key, element);
  if (!v.IsMap())
    fail(doc, v, element, "`" + key + "` must be a map {x, y, z}",
         "write `" + key + ": {x: .., y: ..}`");
  return {read_number(doc, v, "x", element + " " + key),
          read_number(doc, v, "y", element + " " + key)};
}

YAML::Node read_sequence(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                         const std::string& element, bool required) {
  YAML::Node v = parent.IsMap() ? parent[key] : YAML::Node();
  if (!v || v.IsNull()) {
    if (required)
      fail(doc, parent, element, "missing list `" + key + "`", "add `" + key + ": [...]`");
    return YAML::Node(YAML::NodeType::Sequence);
  }
  if (!v.IsSequence()) fail(doc, v, element, "`" + key + "` must be a list", "write it as a list");
  return v;
}

}  // namespace snav::sgraph
