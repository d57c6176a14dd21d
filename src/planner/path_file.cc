#include "snav/planner/path_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "snav/os/input_file.h"

namespace snav::planner {
namespace {

using nlohmann::json;

// A path of more waypoints than this is no path a robot drives (1 mm spacing over 1 km).
constexpr std::size_t kMaxPoints = 1000000;
constexpr double kMaxCoordinate = 1e6;  // m

[[noreturn]] void refuse(const std::string& name, const std::string& where,
                         const std::string& why, const std::string& fix) {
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

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

/// Fields split at `,` or `;` where the line has one (blanks around them are trimmed
/// later), else at runs of blanks.
std::vector<std::string> split_fields(const std::string& line) {
  const bool separated = line.find_first_of(",;") != std::string::npos;
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    const bool blank = ch == ' ' || ch == '\t';
    if (separated ? (ch == ',' || ch == ';') : blank) {
      if (separated || !cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (separated || !blank) {
      cur += ch;
    }
  }
  if (separated || !cur.empty()) out.push_back(cur);
  return out;
}

bool number_of(const std::string& field, double& v) {
  const std::string t = trim(field);
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtod(t.c_str(), &end);
  return end && *end == '\0';
}

void parse_csv(const std::string& text, const std::string& name, PathFile& out) {
  out.format = "csv";
  std::istringstream in(text);
  std::string line;
  int n = 0;
  std::size_t cx = 0, cy = 1;
  bool first = true;
  while (std::getline(in, line)) {
    ++n;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> f = split_fields(t);
    const std::string where = "line " + std::to_string(n);
    double x = 0, y = 0;
    if (first) {
      first = false;
      if (f.empty() || !number_of(f[0], x)) {  // a header: find the x and y columns
        cx = cy = f.size();
        for (std::size_t k = 0; k < f.size(); ++k) {
          std::string h = trim(f[k]);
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
    if (std::max(cx, cy) >= f.size() || !number_of(f[cx], x) || !number_of(f[cy], y))
      refuse(name, where, "'" + t.substr(0, 60) + "' holds no x and y numbers",
             "write one waypoint per line as x,y");
    add_point(out, x, y, name, where);
  }
}

double json_number(const json& v, const std::string& name, const std::string& where) {
  if (!v.is_number()) refuse(name, where, "is not a number", "give x and y in metres");
  return v.get<double>();
}

void parse_json(const std::string& text, const std::string& name, PathFile& out) {
  out.format = "json";
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    refuse(name, "byte " + std::to_string(e.byte), "not valid JSON", "check the syntax");
  } catch (const json::exception& e) {  // a number out of range, for one
    refuse(name, "", std::string("not valid JSON: ") + e.what(), "check the numbers");
  }
  const json* list = &doc;
  if (doc.is_object()) {
    list = nullptr;
    for (const char* key : {"poses", "path", "waypoints"})
      if (doc.contains(key)) {
        list = &doc[key];
        break;
      }
    if (!list)
      refuse(name, "", "a JSON object without `poses`, `path` or `waypoints`",
             "give an array of [x, y] or an object with one of those arrays");
    if (doc.contains("header") && doc["header"].is_object() &&
        doc["header"].value("frame_id", json()).is_string())
      out.frame_id = doc["header"]["frame_id"].get<std::string>();
  }
  if (!list->is_array()) refuse(name, "", "the waypoints are not an array", "give [[x, y], ...]");
  for (std::size_t k = 0; k < list->size(); ++k) {
    const json& p = (*list)[k];
    const std::string where = "waypoint " + std::to_string(k);
    if (p.is_array()) {
      if (p.size() < 2) refuse(name, where, "has fewer than 2 numbers", "write [x, y]");
      add_point(out, json_number(p[0], name, where), json_number(p[1], name, where), name, where);
    } else if (p.is_object()) {
      // Nav2's PoseStamped: pose.position; a plain {x, y} or {position: {x, y}} also.
      const json* q = &p;
      if (q->contains("pose") && (*q)["pose"].is_object()) q = &(*q)["pose"];
      if (q->contains("position") && (*q)["position"].is_object()) q = &(*q)["position"];
      if (!q->contains("x") || !q->contains("y"))
        refuse(name, where, "has no x and y", "write {\"x\": .., \"y\": ..}");
      add_point(out, json_number((*q)["x"], name, where), json_number((*q)["y"], name, where),
                name, where);
    } else {
      refuse(name, where, "is neither [x, y] nor an object", "write [x, y]");
    }
  }
}

void parse_nav2_echo(const std::string& text, const std::string& name, PathFile& out) {
  out.format = "nav2";
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    refuse(name, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg,
           "give the output of `ros2 topic echo --once /plan`");
  }
  // `ros2 topic echo` without --once prints one message per `---`: the first is driven.
  for (const YAML::Node& d : docs) {
    if (!d.IsMap() || !d["poses"]) continue;
    try {
      if (d["header"] && d["header"]["frame_id"])
        out.frame_id = d["header"]["frame_id"].as<std::string>();
      const YAML::Node poses = d["poses"];
      if (!poses.IsSequence())
        refuse(name, "line " + std::to_string(poses.Mark().line + 1), "`poses` is no list",
               "give the output of `ros2 topic echo --once /plan`");
      for (const YAML::Node& p : poses) {
        const std::string where = "line " + std::to_string(p.Mark().line + 1);
        const YAML::Node pos = p["pose"] ? p["pose"]["position"] : p["position"];
        if (!pos || !pos["x"] || !pos["y"])
          refuse(name, where, "a pose without pose.position.x and .y",
                 "give the output of `ros2 topic echo --once /plan`");
        add_point(out, pos["x"].as<double>(), pos["y"].as<double>(), name, where);
      }
    } catch (const YAML::Exception& e) {
      refuse(name, "line " + std::to_string(e.mark.line + 1), "a position that is not a number",
             "give the output of `ros2 topic echo --once /plan`");
    }
    return;
  }
  refuse(name, "", "no document with `poses`", "give the output of `ros2 topic echo --once /plan`");
}

}  // namespace

PathFile parse_path_file(const std::string& text, const std::string& name) {
  PathFile out;
  const std::string t = trim(text);
  if (t.empty()) refuse(name, "", "the file is empty", "give one waypoint per line as x,y");
  if (t[0] == '{' || t[0] == '[')
    parse_json(t, name, out);
  else if (t.find("poses:") != std::string::npos)
    parse_nav2_echo(text, name, out);
  else
    parse_csv(text, name, out);
  if (out.points.empty())
    refuse(name, "", "no waypoints", "give at least the start and the goal");
  return out;
}

PathFile load_path_file(const std::string& path) {
  return parse_path_file(os::read_input_file(path, "path"), path);
}

}  // namespace snav::planner
