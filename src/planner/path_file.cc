#include "snav/planner/path_file.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <streambuf>
#include <string_view>
#include <unordered_set>

#include "snav/os/input_file.h"

namespace snav::planner {
namespace {

using nlohmann::json;

// A path of more waypoints than this is no path a robot drives (1 mm spacing over 1 km).
constexpr std::size_t kMaxPoints = 1000000;
constexpr double kMaxCoordinate = 1e6;  // m
// Deeper than any path format nests; bounds the reader's own stack against `[[[[...`.
constexpr std::size_t kMaxDepth = 64;

const char* const kNav2Fix = "give the output of `ros2 topic echo --once /plan`";

[[noreturn]] void refuse(const std::string& name, const std::string& where, const std::string& why,
                         const std::string& fix) {
  throw std::invalid_argument(name + (where.empty() ? "" : ": " + where) + ": " + why +
                              " (fix: " + fix + ")");
}

void add_point(PathFile& out, double x, double y, const std::string& name,
               const std::string& where) {
  if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > kMaxCoordinate ||
      std::abs(y) > kMaxCoordinate)
    refuse(name, where, "a coordinate is not a finite number within 1e6 m",
           "give x and y in metres, in the scene's frame");
  if (out.points.size() >= kMaxPoints)
    refuse(name, where, "more than 1,000,000 waypoints", "give a sparser path");
  if (!out.points.empty() && out.points.back().x() == x && out.points.back().y() == y) {
    ++out.duplicates;
    return;
  }
  out.points.emplace_back(x, y);
}

std::string_view trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

enum class Number { Decimal, Other, None };

/// Only decimal numbers: [+-] digits [. digits] [e [+-] digits]. What strtod also reads
/// (hexadecimal, inf, nan) is `Other`, refused with its own message; a decimal beyond the
/// double range reads as infinite and is refused as out of range.
Number decimal(std::string_view t, double& v) {
  t = trim(t);
  if (t.empty()) return Number::None;
  std::size_t k = 0;
  auto digits = [&] {
    const std::size_t from = k;
    while (k < t.size() && t[k] >= '0' && t[k] <= '9') ++k;
    return k - from;
  };
  if (t[k] == '+' || t[k] == '-') ++k;
  std::size_t mantissa = digits();
  if (k < t.size() && t[k] == '.') {
    ++k;
    mantissa += digits();
  }
  bool ok = mantissa > 0;
  if (ok && k < t.size() && (t[k] == 'e' || t[k] == 'E')) {
    ++k;
    if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
    ok = digits() > 0;
  }
  if (ok && k == t.size()) {
    // from_chars reads no leading '+'; beyond the double range strtod gives the infinity
    // (or the zero) that the range check then refuses.
    const char* from = t.data() + (t[0] == '+' ? 1 : 0);
    if (std::from_chars(from, t.data() + t.size(), v).ec == std::errc()) return Number::Decimal;
    v = std::strtod(std::string(t).c_str(), nullptr);
    return Number::Decimal;
  }
  const std::string s(t);
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() ? Number::Other : Number::None;
}

std::string shown(std::string_view s) {
  std::string out;
  for (const char c : s.substr(0, 60)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out;
}

// ---- CSV ----------------------------------------------------------------------------

/// Fields split at `,` or `;` where the line has one (blanks around them are trimmed
/// later), else at runs of blanks.
std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  if (line.find_first_of(",;") != std::string_view::npos) {
    std::size_t from = 0;
    for (std::size_t k = 0; k <= line.size(); ++k)
      if (k == line.size() || line[k] == ',' || line[k] == ';') {
        out.push_back(line.substr(from, k - from));
        from = k + 1;
      }
    return out;
  }
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
    const std::size_t from = k;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t') ++k;
    if (k > from) out.push_back(line.substr(from, k - from));
  }
  return out;
}

void parse_csv(std::string_view text, const std::string& name, PathFile& out) {
  out.format = "csv";
  // One waypoint a line at most: reserved, the points cost 16 bytes each, never a spare
  // half of a grown vector.
  out.points.reserve(std::min<std::size_t>(
      kMaxPoints, static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1));
  std::size_t cx = 0, cy = 1, pos = 0;
  int n = 0;
  bool first = true;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++n;
    // `#` starts a comment, on a line of its own or after the fields.
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const std::string_view t = trim(line);
    if (t.empty()) continue;
    const std::vector<std::string_view> f = split_fields(t);
    const std::string where = "line " + std::to_string(n);
    double x = 0, y = 0;
    if (first) {
      first = false;
      if (f.empty() || decimal(f[0], x) == Number::None) {  // a header: the x and y columns
        cx = cy = f.size();
        for (std::size_t k = 0; k < f.size(); ++k) {
          std::string h(trim(f[k]));
          std::transform(h.begin(), h.end(), h.begin(),
                         [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
          if (h == "x") cx = k;
          if (h == "y") cy = k;
        }
        if (cx == f.size() || cy == f.size())
          refuse(name, where, "a header without `x` and `y` columns",
                 "name the columns x and y, or give numbers only");
        continue;
      }
    }
    if (std::max(cx, cy) >= f.size())
      refuse(name, where, "'" + shown(t) + "' holds no x and y numbers",
             "write one waypoint per line as x,y");
    for (const std::size_t c : {cx, cy}) {
      const Number kind = decimal(f[c], c == cx ? x : y);
      if (kind == Number::Other)
        refuse(name, where, "'" + shown(trim(f[c])) + "' is not a decimal number",
               "write coordinates as decimal numbers (1.5, -2e-3); hexadecimal, inf and nan "
               "are no coordinates");
      if (kind == Number::None)
        refuse(name, where, "'" + shown(t) + "' holds no x and y numbers",
               "write one waypoint per line as x,y");
    }
    add_point(out, x, y, name, where);
  }
}

// ---- JSON ---------------------------------------------------------------------------

/// The keys of one object, to refuse one given twice (a JSON reader keeps either).
class KeySet {
 public:
  bool insert(const std::string& k) {
    if (set_.empty() && small_.size() < 16) {
      if (std::find(small_.begin(), small_.end(), k) != small_.end()) return false;
      small_.push_back(k);
      return true;
    }
    if (set_.empty()) set_.insert(small_.begin(), small_.end());
    return set_.insert(k).second;
  }

 private:
  std::vector<std::string> small_;
  std::unordered_set<std::string> set_;
};

/// A waypoint's x and y as read at one place of it (the waypoint itself, `pose`,
/// `position`, `pose.position`).
struct XY {
  bool has_x = false, has_y = false, bad_x = false, bad_y = false;
  double x = 0, y = 0;
};

/// The JSON formats read as they stream by (SAX): no document tree, so a file costs its
/// waypoints' memory, not tens of times its size.
class JsonReader final : public nlohmann::json_sax<json> {
 public:
  JsonReader(const std::string& name, PathFile& out) : name_(name), out_(out) {}

  void finish() {
    if (!list_seen_)
      refuse(name_, "", "a JSON object without `poses`, `path` or `waypoints`",
             "give an array of [x, y] or an object with one of those arrays");
  }

  bool null() override { return scalar(Scalar::Other, 0); }
  bool boolean(bool) override { return scalar(Scalar::Other, 0); }
  bool number_integer(number_integer_t v) override {
    return scalar(Scalar::Number, static_cast<double>(v));
  }
  bool number_unsigned(number_unsigned_t v) override {
    return scalar(Scalar::Number, static_cast<double>(v));
  }
  bool number_float(number_float_t v, const string_t&) override {
    return scalar(Scalar::Number, v);
  }
  bool string(string_t& s) override {
    if (role_here() == Role::FrameId) out_.frame_id = s;
    return scalar(Scalar::Other, 0);
  }
  bool binary(binary_t&) override { return scalar(Scalar::Other, 0); }
  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    Frame& f = stack_.back();
    if (!f.keys.insert(k))
      refuse(name_, where(), "duplicate key `" + shown(k) + "`: only one of them would be read",
             "keep one of them");
    f.key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t byte, const std::string&,
                   const nlohmann::detail::exception& e) override {
    if (e.id == 406)  // a number beyond the double range
      refuse(name_, "byte " + std::to_string(byte), "a number out of range",
             "give x and y in metres, within 1e6 m");
    refuse(name_, "byte " + std::to_string(byte), "not valid JSON", "check the syntax");
  }

 private:
  enum class Role {
    Root,
    List,
    WaypointArray,
    Waypoint,
    Pose,
    Position,
    PosePosition,
    Header,
    FrameId,
    Ignore
  };
  enum class Scalar { Number, Other };
  struct Frame {
    bool object = false;
    Role role = Role::Ignore;
    std::string key;        // the key whose value comes next (objects)
    std::size_t index = 0;  // the next element's index (arrays)
    KeySet keys;
  };

  /// What the value about to be read is, from where it stands.
  Role role_here() const {
    if (stack_.empty()) return Role::Root;
    const Frame& f = stack_.back();
    switch (f.role) {
      case Role::Root:
        if (!f.object) return Role::Ignore;
        if (f.key == "poses" || f.key == "path" || f.key == "waypoints") return Role::List;
        if (f.key == "header") return Role::Header;
        return Role::Ignore;
      case Role::List:
        return Role::Waypoint;
      case Role::Header:
        return f.key == "frame_id" ? Role::FrameId : Role::Ignore;
      case Role::Waypoint:
        if (!f.object) return Role::WaypointArray;
        if (f.key == "pose") return Role::Pose;
        if (f.key == "position") return Role::Position;
        return Role::Ignore;
      case Role::Pose:
        return f.key == "position" ? Role::PosePosition : Role::Ignore;
      default:
        return Role::Ignore;
    }
  }

  std::string waypoint() const { return "waypoint " + std::to_string(waypoint_); }
  std::string where() const {
    for (const Frame& f : stack_)
      if (f.role == Role::Waypoint) return waypoint();
    return "";
  }

  /// The XY record the key of the innermost frame writes to, or null.
  XY* xy_of(const Frame& f) {
    switch (f.role) {
      case Role::Waypoint:
        return &at_[0];
      case Role::Pose:
        return &at_[1];
      case Role::Position:
        return &at_[2];
      case Role::PosePosition:
        return &at_[3];
      default:
        return nullptr;
    }
  }

  bool scalar(Scalar kind, double v) {
    if (stack_.empty()) refuse(name_, "", "the waypoints are not an array", "give [[x, y], ...]");
    Frame& f = stack_.back();
    const Role r = role_here();
    if (r == Role::List) refuse(name_, "", "the waypoints are not an array", "give [[x, y], ...]");
    if (r == Role::Waypoint)
      refuse(name_, waypoint(), "is neither [x, y] nor an object", "write [x, y]");
    if (f.role == Role::Waypoint && !f.object) {  // [x, y, ...]
      if (f.index < 2) {
        if (kind != Scalar::Number)
          refuse(name_, waypoint(), "is not a number", "give x and y in metres");
        (f.index == 0 ? at_[0].x : at_[0].y) = v;
      }
    } else if (XY* xy = xy_of(f); xy && f.object && (f.key == "x" || f.key == "y")) {
      const bool is_x = f.key == "x";
      (is_x ? xy->has_x : xy->has_y) = true;
      (is_x ? xy->bad_x : xy->bad_y) = kind != Scalar::Number;
      (is_x ? xy->x : xy->y) = v;
    }
    ++f.index;
    return true;
  }

  bool open(bool object) {
    if (stack_.size() >= kMaxDepth)
      refuse(name_, "", "nested deeper than " + std::to_string(kMaxDepth) + " levels",
             "give [[x, y], ...]");
    const Role r = role_here();
    if (r == Role::List) {
      if (object) refuse(name_, "", "the waypoints are not an array", "give [[x, y], ...]");
      if (list_seen_)
        refuse(name_, "", "more than one of `poses`, `path` and `waypoints`",
               "give the waypoints once, under one of those keys");
      list_seen_ = true;
    }
    if (r == Role::Root && !object) list_seen_ = true;
    if (r == Role::Waypoint) {
      for (XY& xy : at_) xy = XY{};
      has_pose_ = has_position_ = has_pose_position_ = false;
    }
    if (!stack_.empty() && stack_.back().role == Role::Waypoint && !stack_.back().object &&
        stack_.back().index < 2)
      refuse(name_, waypoint(), "is not a number", "give x and y in metres");
    Frame f;
    f.object = object;
    switch (r) {
      case Role::Root:
        f.role = object ? Role::Root : Role::List;
        break;
      case Role::List:
      case Role::Waypoint:
        f.role = r;
        break;
      case Role::Header:
      case Role::Pose:
      case Role::Position:
      case Role::PosePosition:
        // A `pose` or `position` that is not an object is no place to read x and y from.
        if (object) f.role = r;
        break;
      default:
        break;
    }
    if (f.role == Role::Pose) has_pose_ = true;
    if (f.role == Role::Position) has_position_ = true;
    if (f.role == Role::PosePosition) has_pose_position_ = true;
    stack_.push_back(std::move(f));
    return true;
  }

  bool close() {
    const Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.role == Role::Waypoint) end_waypoint(f);
    if (!stack_.empty()) ++stack_.back().index;
    return true;
  }

  void end_waypoint(const Frame& f) {
    const std::string where = waypoint();
    ++waypoint_;
    if (!f.object) {
      if (f.index < 2) refuse(name_, where, "has fewer than 2 numbers", "write [x, y]");
      add_point(out_, at_[0].x, at_[0].y, name_, where);
      return;
    }
    // Nav2's PoseStamped: pose.position; a plain {x, y} or {position: {x, y}} also.
    const XY& q =
        has_pose_ ? (has_pose_position_ ? at_[3] : at_[1]) : (has_position_ ? at_[2] : at_[0]);
    if (!q.has_x || !q.has_y)
      refuse(name_, where, "has no x and y", "write {\"x\": .., \"y\": ..}");
    if (q.bad_x || q.bad_y) refuse(name_, where, "is not a number", "give x and y in metres");
    add_point(out_, q.x, q.y, name_, where);
  }

  const std::string& name_;
  PathFile& out_;
  std::vector<Frame> stack_;
  XY at_[4];
  bool has_pose_ = false, has_position_ = false, has_pose_position_ = false;
  bool list_seen_ = false;
  std::size_t waypoint_ = 0;
};

void parse_json(std::string_view text, const std::string& name, PathFile& out) {
  out.format = "json";
  JsonReader reader(name, out);
  json::sax_parse(text.begin(), text.end(), &reader);
  reader.finish();
}

// ---- Nav2 echo (YAML) ---------------------------------------------------------------

/// The text as a stream, without a copy.
class ViewBuffer : public std::streambuf {
 public:
  explicit ViewBuffer(std::string_view s) {
    char* p = const_cast<char*>(s.data());
    setg(p, p, p + s.size());
  }
};

/// `nav_msgs/Path` read from yaml-cpp's events as they stream by: no node tree (yaml-cpp's
/// took about 70 bytes of memory per byte of text: 1.16 GB for a 15 MB echo).
class Nav2Reader final : public YAML::EventHandler {
 public:
  Nav2Reader(const std::string& name, PathFile& out) : name_(name), out_(out) {}
  bool found() const { return found_; }

  void OnDocumentStart(const YAML::Mark&) override {
    stack_.clear();
    out_.frame_id.clear();
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { scalar(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    if (key_next()) return take_key(mark, "*");
    const Role r = role_here();
    if (r != Role::Ignore && r != Role::FrameId && r != Role::Root)
      refuse(name_, line(mark), "an alias (`*name`) where the path is read",
             "write the values out; " + std::string(kNav2Fix));
    value_done();
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    scalar(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { close(); }

 private:
  enum class Role {
    Root,          // the document, a map
    Header,        // root.header
    FrameId,       // root.header.frame_id
    Poses,         // root.poses
    Pose,          // poses[k]
    PoseInner,     // poses[k].pose
    Position,      // poses[k].position
    PosePosition,  // poses[k].pose.position
    Coordinate,    // x or y of either position
    Key,           // a key that is itself a map or list
    Ignore
  };
  struct Frame {
    bool map = false;
    Role role = Role::Ignore;
    bool key_next = true;  // maps: the next node is a key
    std::string key;       // maps: the key of the value that comes next
    KeySet keys;           // maps read here: the keys so far
  };

  static std::string line(const YAML::Mark& m) { return "line " + std::to_string(m.line + 1); }
  bool key_next() const { return !stack_.empty() && stack_.back().map && stack_.back().key_next; }

  /// What the value about to be read is, from where it stands.
  Role role_here() const {
    if (stack_.empty()) return Role::Root;
    const Frame& f = stack_.back();
    const std::string& k = f.key;
    switch (f.role) {
      case Role::Root:
        return k == "poses" ? Role::Poses : k == "header" ? Role::Header : Role::Ignore;
      case Role::Header:
        return k == "frame_id" ? Role::FrameId : Role::Ignore;
      case Role::Poses:
        return Role::Pose;
      case Role::Pose:
        return k == "pose" ? Role::PoseInner : k == "position" ? Role::Position : Role::Ignore;
      case Role::PoseInner:
        return k == "position" ? Role::PosePosition : Role::Ignore;
      case Role::Position:
      case Role::PosePosition:
        return k == "x" || k == "y" ? Role::Coordinate : Role::Ignore;
      default:
        return Role::Ignore;
    }
  }

  void take_key(const YAML::Mark& mark, const std::string& k) {
    Frame& f = stack_.back();
    if (f.role != Role::Ignore && f.role != Role::Key && !f.keys.insert(k))
      refuse(name_, line(mark), "duplicate key `" + shown(k) + "`: only one would be read",
             "keep one of them");
    f.key = k;
    f.key_next = false;
  }
  void value_done() {
    if (!stack_.empty() && stack_.back().map) stack_.back().key_next = true;
  }

  void scalar(const YAML::Mark& mark, const std::string* value) {
    if (key_next()) return take_key(mark, value ? *value : "");
    switch (role_here()) {
      case Role::FrameId:
        out_.frame_id = value ? *value : "";
        break;
      case Role::Poses:
        refuse(name_, line(mark), "`poses` is no list", kNav2Fix);
      case Role::Pose:
        refuse(name_, line(mark), "a pose without pose.position.x and .y", kNav2Fix);
      case Role::PoseInner:
        has_inner_ = true;  // and no position in it
        break;
      case Role::Coordinate: {
        double v = 0;
        if (!value || decimal(*value, v) != Number::Decimal)
          refuse(name_, line(mark),
                 "a position that is not a number" +
                     (value ? " ('" + shown(*value) + "')" : std::string(" (empty)")),
                 "give x and y as decimal numbers, in metres");
        const Frame& f = stack_.back();
        XY& xy = at_[f.role == Role::PosePosition ? 1 : 0];
        (f.key == "x" ? xy.has_x : xy.has_y) = true;
        (f.key == "x" ? xy.x : xy.y) = v;
        break;
      }
      default:
        break;
    }
    value_done();
  }

  void open(const YAML::Mark& mark, bool map) {
    if (stack_.size() >= kMaxDepth)
      refuse(name_, line(mark), "nested deeper than " + std::to_string(kMaxDepth) + " levels",
             kNav2Fix);
    Role r = key_next() ? Role::Key : role_here();
    switch (r) {
      case Role::Root:
        if (!map) r = Role::Ignore;  // a document that is a list: no path in it
        break;
      case Role::Poses:
        if (map) refuse(name_, line(mark), "`poses` is no list", kNav2Fix);
        found_ = true;
        break;
      case Role::Pose:
        if (!map) refuse(name_, line(mark), "a pose without pose.position.x and .y", kNav2Fix);
        at_[0] = at_[1] = XY{};
        has_inner_ = false;
        pose_line_ = mark.line + 1;
        break;
      case Role::PoseInner:
        has_inner_ = true;
        [[fallthrough]];
      case Role::Header:
      case Role::Position:
      case Role::PosePosition:
        if (!map) r = Role::Ignore;  // holds no x and y (refused with its pose)
        break;
      case Role::Coordinate:
        refuse(name_, line(mark), "a position that is not a number",
               "give x and y as decimal numbers, in metres");
      case Role::FrameId:
        r = Role::Ignore;
        break;
      default:
        break;
    }
    Frame f;
    f.map = map;
    f.role = r;
    stack_.push_back(std::move(f));
  }

  void close() {
    const Role r = stack_.back().role;
    stack_.pop_back();
    if (r == Role::Key) {  // a map or list as a key: no key this reader reads
      stack_.back().key.clear();
      stack_.back().key_next = false;
      return;
    }
    if (r == Role::Pose) {
      // Nav2's PoseStamped: pose.position; a bare {position: {x, y}} also.
      const XY& q = at_[has_inner_ ? 1 : 0];
      const std::string where = "line " + std::to_string(pose_line_);
      if (!q.has_x || !q.has_y)
        refuse(name_, where, "a pose without pose.position.x and .y", kNav2Fix);
      add_point(out_, q.x, q.y, name_, where);
    }
    value_done();
  }

  const std::string& name_;
  PathFile& out_;
  std::vector<Frame> stack_;
  XY at_[2];  // poses[k].position, poses[k].pose.position
  bool has_inner_ = false, found_ = false;
  int pose_line_ = 0;
};

void parse_nav2_echo(std::string_view text, const std::string& name, PathFile& out) {
  out.format = "nav2";
  ViewBuffer buffer(text);
  std::istream in(&buffer);
  Nav2Reader reader(name, out);
  try {
    YAML::Parser parser(in);
    // `ros2 topic echo` without --once prints one message per `---`: the first is driven,
    // and what follows it is not read.
    while (parser.HandleNextDocument(reader))
      if (reader.found()) return;
  } catch (const YAML::Exception& e) {
    refuse(name, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg, kNav2Fix);
  }
  refuse(name, "", "no document with `poses`", kNav2Fix);
}

}  // namespace

PathFile parse_path_file(const std::string& text, const std::string& name) {
  PathFile out;
  std::string_view all(text);
  // A byte order mark, as editors on Windows write: UTF-8's is skipped, UTF-16's refused.
  if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);
  if (all.substr(0, 2) == "\xFF\xFE" || all.substr(0, 2) == "\xFE\xFF")
    refuse(name, "", "UTF-16 text", "save the file as UTF-8 (or ASCII)");
  const std::string_view t = trim(all);
  if (t.empty()) refuse(name, "", "the file is empty", "give one waypoint per line as x,y");
  if (t[0] == '{' || t[0] == '[')
    parse_json(t, name, out);
  else if (t.find("poses:") != std::string_view::npos)
    parse_nav2_echo(all, name, out);
  else
    parse_csv(all, name, out);
  if (out.points.empty()) refuse(name, "", "no waypoints", "give at least the start and the goal");
  return out;
}

PathFile load_path_file(const std::string& path) {
  return parse_path_file(os::read_input_file(path, "path"), path);
}

}  // namespace snav::planner
