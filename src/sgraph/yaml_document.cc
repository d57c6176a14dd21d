#include "snav/sgraph/yaml_document.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "snav/os/input_file.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/text.h"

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

// yaml-cpp keeps every pair of a map and answers a lookup with the first, so a key written
// twice would silently lose its second value: every map of the document is checked.
void refuse_duplicate_keys(const YamlDocument& doc) {
  std::vector<YAML::Node> todo{doc.root};
  // Containers by their place in the text: an alias is walked once (no exponential blow-up
  // from aliases of aliases) and a cycle (`&a [*a]`) ends.
  std::set<std::pair<int, int>> seen;
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (!n.IsMap() && !n.IsSequence()) continue;
    const YAML::Mark mark = n.Mark();
    if (mark.pos >= 0 && !seen.insert({mark.pos, static_cast<int>(n.Type())}).second) continue;
    if (n.IsSequence()) {
      for (const YAML::Node& item : n) todo.push_back(item);
      continue;
    }
    std::unordered_map<std::string, int> lines;
    for (const auto& kv : n) {
      if (kv.first.IsScalar()) {
        const auto [it, fresh] = lines.emplace(kv.first.Scalar(), doc.line_of(kv.first));
        if (!fresh)
          throw SceneError(doc.where(kv.first), "",
                           "duplicate key `" + kv.first.Scalar() + "` (also at line " +
                               std::to_string(it->second) + "): only the first would be read",
                           "keep one of them");
      } else {
        todo.push_back(kv.first);
      }
      todo.push_back(kv.second);
    }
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
  refuse_duplicate_keys(doc);
  return doc;
}

YamlDocument read_last_document(const std::string& file) {
  std::string text;
  try {
    text = os::read_input_file(file, "YAML or JSON document");
  } catch (const os::InputFileError& e) {
    throw SceneError({file, 0}, "", e.reason());
  }
  return parse_last_document(text, file);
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

double read_number_value(const YamlDocument& doc, const YAML::Node& value, const std::string& key,
                         const std::string& element) {
  return to_number(doc, value, key, element);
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

std::string read_name_or(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                         const std::string& element, const std::string& fallback) {
  const std::string name = read_string_or(doc, parent, key, element, fallback);
  if (const std::string why = name_problem(name); !why.empty())
    fail(doc, parent[key], element, "`" + key + "` " + why,
         "names are shown in terminals, drawings and reports: use printable UTF-8 text");
  return name;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  // Three rows of the table: the swap looks two rows back.
  std::vector<std::size_t> back(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], back[j - 2] + 1);
    }
    std::swap(back, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

namespace {
// A key this close to a known one is taken for a misspelling of it: short foreign keys need
// an exact near miss, since two letters are one edit from many others.
bool looks_like_typo(const std::string& key, std::size_t distance) {
  if (key.size() < 4) return false;
  return distance <= (key.size() <= 5 ? 1u : 2u);
}
}  // namespace

void check_keys(const YamlDocument& doc, const YAML::Node& node, const std::string& element,
                const std::vector<std::string>& known, UnknownKeys mode,
                const std::vector<std::string>& foreign) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {
      if (mode == UnknownKeys::Refuse)
        fail(doc, kv.first, element, "a key must be a plain name", "write `name: value`");
      continue;
    }
    const std::string& key = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), key) != known.end() ||
        std::find(foreign.begin(), foreign.end(), key) != foreign.end())
      continue;
    std::string nearest;
    std::size_t best = std::string::npos;
    for (const std::string& k : known) {
      const std::size_t d = edit_distance(key, k);
      if (d < best) best = d, nearest = k;
    }
    const bool typo = !nearest.empty() && looks_like_typo(key, best);
    if (mode == UnknownKeys::RefuseTypos && !typo) continue;
    const bool close = !nearest.empty() && best <= std::max<std::size_t>(2, key.size() / 3);
    std::string all;
    for (const std::string& k : known) all += (all.empty() ? "" : ", ") + k;
    fail(doc, kv.first, element, "unknown key `" + key + "`",
         close ? "did you mean `" + nearest + "`?" : "the keys here are " + all);
  }
}

}  // namespace snav::sgraph
