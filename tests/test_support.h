// Helpers shared by the tests: paths to the source tree and small scenes written as text.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace snav::test {

/// The repository root (compiled in).
std::string source_dir();

/// A fresh empty folder under the system temp dir, removed at exit of the test binary.
std::filesystem::path temp_dir();
/// SNAV_REQUIRE_EGL=1: this machine promises headless rendering, so its absence fails a test.
bool egl_required();
/// The whole file at `path` (empty when it cannot be read).
std::string read_file(const std::string& path);
/// Writes `text` to `name` in temp_dir() and returns the path.
std::string write_temp(const std::string& name, const std::string& text);

/// YAML for one axis-aligned rectangular room [x0,x1]x[y0,y1] with planes as S-Graphs
/// writes them (d <= 0), as an item of `rooms:`.
std::string rect_room_yaml(long id, double x0, double x1, double y0, double y1,
                           const std::string& name = "");
/// YAML for one doorway item of `doorways:`.
std::string doorway_yaml(long id, long r1, long r2, double x, double y, double width = 0.9);
/// A whole scene: `rooms:` with `rooms` and `doorways:` with `doors`.
std::string scene_yaml(const std::vector<std::string>& rooms,
                       const std::vector<std::string>& doors);
/// Two rooms side by side, [0,4]x[0,3] and [4.2,8]x[0,3], joined by doorway 100 at (4.1, 1.5).
std::string two_room_scene();

}  // namespace snav::test
