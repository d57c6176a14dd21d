#include "snav/building/bim_walls.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "snav/os/input_file.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/text.h"
#include "snav/sgraph/yaml_document.h"

namespace snav::building {
namespace {

using sgraph::SceneError;
using sgraph::SourceLocation;

// Beyond this a coordinate or length is a unit mistake (millimetres), not a building.
constexpr double kMaxMagnitude = 1e4;
const char* const kCsvHeader = "TAG,X-min,Y-min,Z-min,X-nor,Y-nor,Length,thickness";

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void check_number(double v, const std::string& field, const SourceLocation& at,
                  const std::string& element) {
  if (!std::isfinite(v))
    throw SceneError(at, element, "`" + field + "` is not a finite number",
                     "give `" + field + "` in metres");
  if (std::abs(v) > kMaxMagnitude)
    throw SceneError(at, element,
                     "`" + field + "` = " + fmt(v) + " is beyond " + fmt(kMaxMagnitude) + " m",
                     "give lengths in metres (not millimetres)");
}

// The checks that do not depend on the format; `nx`, `ny` as read (not yet normalised).
void finish_element(Element& e, double nx, double ny, const std::string& element) {
  const double n = std::hypot(nx, ny);
  if (n < 1e-9)
    throw SceneError(e.where, element, "the normal (X-nor, Y-nor) is zero",
                     "give the 2D normal of the element's face");
  e.normal = map::Point(nx / n, ny / n);
  if (!(e.length > 0))
    throw SceneError(e.where, element, "`Length` = " + fmt(e.length) + " is not positive",
                     "give the element's length along its face, in metres");
  // Its box (rooms and doorways lie within the boxes) must hold coordinates a scene may.
  const map::Polygon box = element_box(e, 0.0);
  for (const map::Point& p : box.outer())
    if (std::abs(p.x()) > sgraph::kMaxCoordinate || std::abs(p.y()) > sgraph::kMaxCoordinate)
      throw SceneError(
          e.where, element,
          "its box reaches (" + fmt(p.x()) + ", " + fmt(p.y()) + ") m, beyond the " +
              fmt(sgraph::kMaxCoordinate) + " m a scene may hold",
          "give coordinates in metres, within " + fmt(sgraph::kMaxCoordinate) + " m of the origin");
}

void refuse_duplicate(std::set<long long>& seen, const Element& e, const std::string& element) {
  if (!seen.insert(e.tag).second)
    throw SceneError(e.where, element, "duplicate TAG " + std::to_string(e.tag),
                     "give every element its own TAG");
}

// --- JSON ---

struct JsonElement {
  const nlohmann::json& obj;
  const SourceLocation& at;
  std::string element;

  const nlohmann::json& field(const char* key) const {
    const auto it = obj.find(key);
    if (it == obj.end())
      throw SceneError(at, element, std::string("missing field `") + key + "`",
                       std::string("add `") + key + "` to the element");
    return *it;
  }
  double number(const char* key) const {
    const nlohmann::json& v = field(key);
    if (!v.is_number())
      throw SceneError(at, element, std::string("`") + key + "` is not a number",
                       std::string("write `") + key + "` as a number");
    const double d = v.get<double>();
    check_number(d, key, at, element);
    return d;
  }
  long long integer(const char* key) const {
    const nlohmann::json& v = field(key);
    if (!v.is_number_integer())
      throw SceneError(at, element, std::string("`") + key + "` is not an integer",
                       std::string("write `") + key + "` as a whole number");
    // nlohmann reads a whole number above int64 as unsigned; as an id it would wrap.
    if (v.is_number_unsigned() &&
        v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()))
      throw SceneError(at, element,
                       std::string("`") + key + "` = " + v.dump() + " is outside the 64-bit ids",
                       std::string("give `") + key +
                           "` between -9223372036854775808 and "
                           "9223372036854775807");
    return v.get<long long>();
  }
};

int line_of(const std::string& text, std::size_t byte) {
  int line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// The line each element of the top-level array starts on (nlohmann keeps no positions).
std::vector<int> element_lines(const std::string& text) {
  std::vector<int> lines;
  int line = 1, depth = 0;
  bool in_string = false, next_starts = false;  // the next value begins an element
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (next_starts && c != ']') lines.push_back(line);
    next_starts = false;
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      next_starts = depth == 0 && c == '[';
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 1) {
      next_starts = true;
    }
  }
  return lines;
}

// --- CSV ---

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = line.find(',', start);
    out.push_back(trim(line.substr(start, c == std::string::npos ? std::string::npos : c - start)));
    if (c == std::string::npos) return out;
    start = c + 1;
  }
}

// A decimal number: [+-] digits [. digits] [e [+-] digits], digits on one side of the point
// at least. strtod alone also reads hex ("0x10" is 16), "inf" and "nan": a CSV written by a
// person or a spreadsheet means none of those.
bool is_decimal(const std::string& s) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - from;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

double csv_number(const std::string& s, const char* field, const SourceLocation& at,
                  const std::string& element) {
  // nan and inf are read, to be refused as not finite.
  std::string word = s.substr(s.empty() || (s[0] != '+' && s[0] != '-') ? 0 : 1);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool readable = is_decimal(s) || word == "nan" || word == "inf" || word == "infinity";
  char* end = nullptr;
  const double v = readable ? std::strtod(s.c_str(), &end) : 0.0;
  if (!readable || end != s.c_str() + s.size())
    throw SceneError(
        at, element,
        std::string("`") + field + "` = '" + sgraph::printable(s) + "' is not a number",
        std::string("write `") + field + "` as a number in metres");
  check_number(v, field, at, element);
  return v;
}

bool looks_binary(const std::string& text) {
  const std::size_t n = std::min<std::size_t>(text.size(), 512);
  for (std::size_t i = 0; i < n; ++i)
    if (text[i] == '\0') return true;
  return text.rfind("\x89PNG", 0) == 0 || text.rfind("\xff\xd8", 0) == 0;
}

// Whether the text opens with a UTF-8 byte order mark, as editors on Windows write it: not
// part of the content, so skipped.
bool has_bom(const std::string& text) { return text.rfind("\xEF\xBB\xBF", 0) == 0; }

}  // namespace

std::string Element::label() const {
  return std::string(type == Type::Door ? "door" : "wall") + " TAG " + std::to_string(tag);
}

map::Polygon element_box(const Element& e, double face_depth) {
  const double th = e.is_face() ? face_depth : e.thickness;
  const map::Point t = e.tangent();
  const double ax = e.corner.x(), ay = e.corner.y();
  const double bx = ax - e.normal.x() * th, by = ay - e.normal.y() * th;
  const double dx = ax + t.x() * e.length, dy = ay + t.y() * e.length;
  map::Polygon p;
  p.outer() = {{ax, ay}, {dx, dy}, {dx + bx - ax, dy + by - ay}, {bx, by}, {ax, ay}};
  map::bg::correct(p);
  return p;
}

map::Point element_center(const Element& e) {
  const map::Point t = e.tangent();
  return {e.corner.x() + 0.5 * (t.x() * e.length - e.normal.x() * e.thickness),
          e.corner.y() + 0.5 * (t.y() * e.length - e.normal.y() * e.thickness)};
}

std::vector<Element> parse_bim_json(const std::string& text, const std::string& name) {
  if (has_bom(text)) return parse_bim_json(text.substr(3), name);
  const std::vector<int> lines = element_lines(text);
  // A key twice in one object: nlohmann keeps one of the two silently; refused here as the
  // YAML readers refuse it.
  std::vector<std::set<std::string>> keys;  // per open object
  long element = -1;
  auto no_duplicates = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) {
      if (keys.empty()) ++element;
      keys.emplace_back();
    } else if (event == Event::object_end) {
      keys.pop_back();
    } else if (event == Event::key && !keys.back().insert(parsed.get<std::string>()).second) {
      const std::size_t i = static_cast<std::size_t>(element);
      throw SceneError({name, i < lines.size() ? lines[i] : 0},
                       "element " + std::to_string(element),
                       "duplicate key `" + sgraph::printable(parsed.get<std::string>()) + "`",
                       "give each field of an element once");
    }
    return true;
  };
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text, no_duplicates);
  } catch (const nlohmann::json::parse_error& ex) {
    throw SceneError({name, line_of(text, ex.byte)}, "",
                     std::string("not valid JSON: ") + ex.what(),
                     "give a BIM walls file: a JSON array of wall and door elements");
  } catch (const nlohmann::json::exception& ex) {
    throw SceneError({name, 0}, "", std::string("not readable JSON: ") + ex.what(),
                     "give a BIM walls file: a JSON array of wall and door elements");
  }
  if (!doc.is_array())
    throw SceneError({name, 1}, "", "the JSON is not an array of elements",
                     "give a BIM walls file: a JSON array of wall and door elements");
  if (doc.empty())
    throw SceneError({name, 1}, "", "the file holds no elements", "give the walls of the plan");
  std::vector<Element> out;
  std::set<long long> tags;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const SourceLocation at{name, i < lines.size() ? lines[i] : 0};
    const std::string index = "element " + std::to_string(i);
    if (!doc[i].is_object())
      throw SceneError(at, index, "is not an object", "write each element as {\"type\": ...}");
    JsonElement j{doc[i], at, index};
    Element e;
    e.index = static_cast<int>(i);
    e.where = at;
    e.tag = j.integer("TAG");
    j.element = index + " (TAG " + std::to_string(e.tag) + ")";
    const nlohmann::json& type = j.field("type");
    if (type == "wall") {
      e.type = Element::Type::Wall;
    } else if (type == "door") {
      e.type = Element::Type::Door;
    } else {
      throw SceneError(at, j.element, "unknown type " + sgraph::printable(type.dump()),
                       "use \"wall\" or \"door\"");
    }
    e.corner = map::Point(j.number("X-min"), j.number("Y-min"));
    e.z = j.number("Z-min");
    const double nx = j.number("X-nor"), ny = j.number("Y-nor");
    e.length = j.number("Length");
    // The companion file of faces writes a plane's thickness as "".
    const nlohmann::json& th = j.field("thickness");
    if (!(th.is_string() && th.get<std::string>().empty())) e.thickness = j.number("thickness");
    if (e.type == Element::Type::Door) {
      e.r1 = j.integer("r1");
      e.r2 = j.integer("r2");
    }
    finish_element(e, nx, ny, j.element);
    refuse_duplicate(tags, e, j.element);
    out.push_back(e);
  }
  return out;
}

std::vector<Element> parse_is_graphs_csv(const std::string& text, const std::string& name) {
  if (has_bom(text)) return parse_is_graphs_csv(text.substr(3), name);
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  std::string header;
  while (header.empty() && std::getline(in, line)) {
    ++lineno;
    header = trim(line);
  }
  if (header.rfind("\xef\xbb\xbf", 0) == 0) header = header.substr(3);  // a BOM
  std::string compact;
  for (char c : header)
    if (c != ' ' && c != '\t') compact += c;
  if (compact != kCsvHeader)
    throw SceneError(
        {name, lineno}, "",
        "the header is '" + sgraph::printable(header.substr(0, 80)) + "', not '" + kCsvHeader + "'",
        "give an iS-Graphs BIM CSV (one wall surface a row)");
  std::vector<Element> out;
  std::set<long long> tags;
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty()) continue;
    const SourceLocation at{name, lineno};
    const std::string row = "row " + std::to_string(out.size() + 1);
    const std::vector<std::string> f = split_commas(line);
    if (f.size() != 8)
      throw SceneError(at, row, "has " + std::to_string(f.size()) + " fields, not 8",
                       std::string("write the row as ") + kCsvHeader);
    Element e;
    e.where = at;
    e.index = static_cast<int>(out.size());
    char* end = nullptr;
    errno = 0;
    const bool whole = !f[0].empty() && f[0].find_first_not_of("+-0123456789") == std::string::npos;
    e.tag = whole ? std::strtoll(f[0].c_str(), &end, 10) : 0;
    if (!whole || end != f[0].c_str() + f[0].size())
      throw SceneError(at, row, "`TAG` = '" + sgraph::printable(f[0]) + "' is not an integer",
                       "write `TAG` as a whole number in decimal");
    if (errno == ERANGE)
      throw SceneError(at, row, "`TAG` = " + f[0] + " is outside the 64-bit ids",
                       "give `TAG` between -9223372036854775808 and 9223372036854775807");
    const std::string element = row + " (TAG " + std::to_string(e.tag) + ")";
    e.corner =
        map::Point(csv_number(f[1], "X-min", at, element), csv_number(f[2], "Y-min", at, element));
    e.z = csv_number(f[3], "Z-min", at, element);
    const double nx = csv_number(f[4], "X-nor", at, element);
    const double ny = csv_number(f[5], "Y-nor", at, element);
    e.length = csv_number(f[6], "Length", at, element);
    e.thickness = f[7].empty() ? 0.0 : csv_number(f[7], "thickness", at, element);
    finish_element(e, nx, ny, element);
    refuse_duplicate(tags, e, element);
    out.push_back(e);
  }
  if (out.empty())
    throw SceneError({name, lineno}, "", "the file holds a header but no rows",
                     "give the wall surfaces of the plan");
  return out;
}

std::vector<Element> parse_wall_plan(const std::string& text, const std::string& name,
                                     bool* is_csv) {
  if (is_csv) *is_csv = false;
  // Past a byte order mark, which each parser skips itself.
  const std::size_t first = text.find_first_not_of(" \t\r\n", has_bom(text) ? 3 : 0);
  const std::string fix =
      "give a BIM walls JSON (an array of wall and door elements) or an iS-Graphs CSV";
  if (first == std::string::npos) throw SceneError({name, 1}, "", "the file is empty", fix);
  if (looks_binary(text))
    throw SceneError({name, 1}, "", "a binary file (an image?), not a wall plan", fix);
  if (text[first] == '[') return parse_bim_json(text, name);
  std::string opening = text.substr(first, text.find('\n', first) - first);
  if (opening.rfind("TAG", 0) == 0) {
    if (is_csv) *is_csv = true;
    return parse_is_graphs_csv(text, name);
  }
  if (text[first] == '{')
    throw SceneError({name, line_of(text, first)}, "",
                     "a JSON object, not the BIM walls array of elements", fix);
  const bool scene =
      text.find("rooms:") != std::string::npos || text.find("doorways:") != std::string::npos;
  throw SceneError({name, line_of(text, first)}, "",
                   scene ? "a scene (YAML with rooms or doorways), not a wall plan"
                         : "neither a BIM walls JSON nor an iS-Graphs CSV",
                   scene ? "load a scene with the scene commands; import a wall plan here" : fix);
}

std::vector<Element> read_wall_plan(const std::string& path, bool* is_csv) {
  return parse_wall_plan(os::read_input_file(path, "wall plan"), path, is_csv);
}

}  // namespace snav::building
