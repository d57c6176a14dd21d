// A path made by another planner, read from a file: waypoints as CSV or JSON, or a Nav2
// `nav_msgs/Path` as `ros2 topic echo --once /plan` prints it. The harness drives and judges
// it like an S-Nav plan.
#pragma once

#include <string>
#include <vector>

#include "snav/map/geometry.h"

namespace snav::planner {

struct PathFile {
  std::vector<map::Point> points;  // in the scene's frame, m
  std::string format;              // "csv", "json" or "nav2"
  std::string frame_id;            // a Nav2 path's header frame ("" when none)
  int duplicates = 0;              // consecutive repeated waypoints dropped (Nav2 emits them)
};

/// The format is told by the content: JSON starts with `{` or `[`; a YAML document with
/// `poses:` is a Nav2 echo; anything else is CSV (`x,y` per line, a header naming `x` and
/// `y` columns optional, `#` comments). JSON: `[[x, y], ...]`, `[{"x":..,"y":..}, ...]`, or
/// an object with such a `path` / `waypoints` array, or Nav2's `poses` (pose.position).
/// Throws std::invalid_argument naming the file, the line or element, and the fix.
PathFile parse_path_file(const std::string& text, const std::string& name);
/// Reads `path` (a regular file within the input limit) and parses it.
PathFile load_path_file(const std::string& path);

}  // namespace snav::planner
