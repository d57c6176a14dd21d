#include "test_support.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>

namespace snav::test {

std::string source_dir() { return SNAV_TEST_SOURCE_DIR; }

namespace {
struct TempRoot {
  std::filesystem::path path;
  TempRoot() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("snav_test_" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

bool egl_required() {
  const char* v = std::getenv("SNAV_REQUIRE_EGL");
  return v && std::string(v) == "1";
}

std::filesystem::path temp_dir() {
  static TempRoot root;
  return root.path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path p = temp_dir() / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
}  // namespace

std::string rect_room_yaml(long id, double x0, double x1, double y0, double y1,
                           const std::string& name) {
  const long p = id * 10;
  std::string s = "  - id: " + std::to_string(id) + "\n";
  if (!name.empty()) s += "    name: " + name + "\n";
  s += "    room_length: {x: " + num(x1 - x0) + ", y: " + num(y1 - y0) + ", z: 0}\n";
  s += "    room_center: {position: {x: " + num(0.5 * (x0 + x1)) + ", y: " + num(0.5 * (y0 + y1)) +
       ", z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}\n";
  s += "    x_planes:\n      - {id: " + std::to_string(p + 1) +
       ", nx: 1, ny: 0, nz: 0, d: " + num(-x0) + "}\n";
  s += "      - {id: " + std::to_string(p + 2) + ", nx: 1, ny: 0, nz: 0, d: " + num(-x1) + "}\n";
  s += "    y_planes:\n      - {id: " + std::to_string(p + 3) +
       ", nx: 0, ny: 1, nz: 0, d: " + num(-y0) + "}\n";
  s += "      - {id: " + std::to_string(p + 4) + ", nx: 0, ny: 1, nz: 0, d: " + num(-y1) + "}\n";
  return s;
}

std::string doorway_yaml(long id, long r1, long r2, double x, double y, double width) {
  return "  - {id: " + std::to_string(id) + ", room1_id: " + std::to_string(r1) +
         ", room2_id: " + std::to_string(r2) + ", door_pos_w: {x: " + num(x) + ", y: " + num(y) +
         ", z: 0}, width: " + num(width) + "}\n";
}

std::string scene_yaml(const std::vector<std::string>& rooms,
                       const std::vector<std::string>& doors) {
  std::string s = "rooms:\n";
  for (const auto& r : rooms) s += r;
  s += doors.empty() ? "doorways: []\n" : "doorways:\n";
  for (const auto& d : doors) s += d;
  return s;
}

std::string two_room_scene() {
  return scene_yaml(
      {rect_room_yaml(1, 0, 4, 0, 3, "kitchen"), rect_room_yaml(2, 4.2, 8, 0, 3, "lobby")},
      {doorway_yaml(100, 1, 2, 4.1, 1.5)});
}

}  // namespace snav::test
