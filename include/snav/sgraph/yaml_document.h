// Helpers for reading scene fields out of yaml-cpp nodes with checked types, finite
// values and file:line locations. Shared by the RoomsData loader and the Graph importer.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "snav/sgraph/scene.h"

namespace snav::sgraph {

/// One YAML document cut out of a (possibly multi-message) file.
struct YamlDocument {
  YAML::Node root;
  std::string file;
  int line_offset = 0;  // 0-based line in `file` where the document's text starts
  std::vector<std::string> warnings;

  /// 1-based line of `node` in the file (0 when the node has no mark).
  int line_of(const YAML::Node& node) const;
  SourceLocation where(const YAML::Node& node) const { return {file, line_of(node)}; }
};

/// Reads `file` and returns its last whole message. A `ros2 topic echo` stream ends each
/// message with a `---` line; in a stream of several, a trailing message without its `---`
/// was cut off and is skipped (with a warning). Throws SceneError on unreadable or
/// unparseable text.
YamlDocument read_last_document(const std::string& file);
/// Same, from text already in memory (`file` names it in messages). Both refuse a map that
/// holds a key twice, anywhere in the document (yaml-cpp silently keeps the first).
YamlDocument parse_last_document(const std::string& text, const std::string& file);

/// Largest magnitude accepted for any coordinate or length, metres: beyond it a value is a
/// unit or parse mistake, not a building.
inline constexpr double kMaxCoordinate = 1.0e4;

/// Field readers: throw SceneError naming `element` and the key when the field is
/// missing (if required), of the wrong type, non-finite or implausibly large.
double read_number(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                   const std::string& element);
double read_number_or(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                      const std::string& element, double fallback);
/// A number that is a node of its own (a list element), checked as read_number checks a
/// field; `key` names it in messages.
double read_number_value(const YamlDocument& doc, const YAML::Node& value, const std::string& key,
                         const std::string& element);
/// An integer field in [min, max] (counts, seeds: no magnitude limit of lengths).
long long read_integer_or(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                          const std::string& element, long long fallback, long long min,
                          long long max);
Id read_id(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
           const std::string& element);
std::string read_string_or(const YamlDocument& doc, const YAML::Node& parent,
                           const std::string& key, const std::string& element,
                           const std::string& fallback);
/// A map field with numeric `x` and `y` (z is ignored: the map is 2D).
Vec2 read_xy(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
             const std::string& element);
/// A sequence field; an absent key gives an empty sequence node.
YAML::Node read_sequence(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                         const std::string& element, bool required);
/// A string field that names something (a room, a suite, a case): as read_string_or, and
/// refused when it holds a control character or is not valid UTF-8.
std::string read_name_or(const YamlDocument& doc, const YAML::Node& parent, const std::string& key,
                         const std::string& element, const std::string& fallback);

/// Optimal-string-alignment distance: an insertion, a deletion, a substitution or a swap of
/// two neighbouring characters each count one.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// What check_keys does with a key it does not know.
enum class UnknownKeys {
  Refuse,       // any: a format of our own, where an unknown key is a mistake
  RefuseTypos,  // only one a typo away from a known key: a ROS message, whose other fields
                // (other message versions) are ignored
};

/// Throws SceneError at the first key of the map `node` that `known` lacks, naming the key
/// and the nearest known one ("did you mean `bounds`?"). Keys in `foreign` are let through.
void check_keys(const YamlDocument& doc, const YAML::Node& node, const std::string& element,
                const std::vector<std::string>& known, UnknownKeys mode = UnknownKeys::Refuse,
                const std::vector<std::string>& foreign = {});

}  // namespace snav::sgraph
