#include "snav/harness/map_summary.h"

#include <mujoco/mujoco.h>
#include <ompl/config.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <boost/version.hpp>
#include <cstdio>

#include "snav/build_info.h"

namespace snav::harness {

nlohmann::json versions_json() {
  return {{"snav_version", kVersion},
          {"build_type", kBuildType},
          {"compiler", kCompiler},
          {"mujoco", mj_versionString()},
          // Debian's OMPL 1.5.2 defines OMPL_VERSION as "": the numeric parts are right.
          {"ompl", std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) +
                       "." + std::to_string(OMPL_PATCH_VERSION)},
          {"boost", std::to_string(BOOST_VERSION / 100000) + "." +
                        std::to_string(BOOST_VERSION / 100 % 1000) + "." +
                        std::to_string(BOOST_VERSION % 100)}};
}

nlohmann::json provenance_json() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  nlohmann::json j = versions_json();
  j["host"] = host;
  return j;
}

namespace {
nlohmann::json ring_json(const map::Polygon& poly) {
  nlohmann::json pts = nlohmann::json::array();
  const auto& ring = poly.outer();
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) pts.push_back({ring[k].x(), ring[k].y()});
  return pts;
}
}  // namespace

nlohmann::json map_summary_json(const sgraph::Scene& scene, const map::GlobalMap& m) {
  nlohmann::json rooms = nlohmann::json::array();
  for (const map::RoomContour& r : m.rooms()) {
    nlohmann::json doors = nlohmann::json::array();
    for (const map::DoorwayPassage& d : m.doorways())
      if (d.room1_id == r.id || d.room2_id == r.id) doors.push_back(d.id);
    rooms.push_back({{"id", r.id},
                     {"name", r.name},
                     {"corridor", r.corridor},
                     {"center", {r.center.x(), r.center.y()}},
                     {"area_m2", r.area},
                     {"doorways", doors},
                     {"contour", ring_json(r.polygon)}});
  }
  nlohmann::json doors = nlohmann::json::array();
  for (const map::DoorwayPassage& d : m.doorways())
    doors.push_back({{"id", d.id},
                     {"rooms", {d.room1_id, d.room2_id}},
                     {"center", {d.center.x(), d.center.y()}},
                     {"width_m", d.width},
                     {"wall_thickness_m", d.depth},
                     {"open", d.open},
                     {"passage", ring_json(d.polygon)}});
  const map::Box& b = m.bounds();
  const map::SignedDistanceField& f = m.sdf();
  return {{"scene", scene.source},
          {"rooms", rooms},
          {"doorways", doors},
          {"free_area_m2", m.free_area()},
          {"free_space_components", m.free_space().size()},
          {"bounding_box",
           {{"min", {b.min_corner().x(), b.min_corner().y()}},
            {"max", {b.max_corner().x(), b.max_corner().y()}}}},
          {"sdf",
           {{"resolution_m", f.resolution()},
            {"cells", {f.width(), f.height()}},
            {"memory_bytes", f.memory_bytes()}}},
          {"provenance", provenance_json()}};
}

std::string map_summary_text(const sgraph::Scene& scene, const map::GlobalMap& m) {
  char line[512];
  std::string out;
  const map::Box& b = m.bounds();
  std::snprintf(line, sizeof line,
                "%s: %zu rooms, %zu doorways, free area %.2f m^2 in %zu component(s)\n",
                scene.source.c_str(), m.rooms().size(), m.doorways().size(), m.free_area(),
                m.free_space().size());
  out += line;
  std::snprintf(line, sizeof line, "bounding box: (%.2f, %.2f) .. (%.2f, %.2f), %.2f m x %.2f m\n",
                b.min_corner().x(), b.min_corner().y(), b.max_corner().x(), b.max_corner().y(),
                b.max_corner().x() - b.min_corner().x(), b.max_corner().y() - b.min_corner().y());
  out += line;
  for (const map::RoomContour& r : m.rooms()) {
    std::snprintf(line, sizeof line, "  room %-4lld %-14s %6.2f m^2%s\n",
                  static_cast<long long>(r.id), r.name.c_str(), r.area,
                  r.corridor ? "  (corridor)" : "");
    out += line;
  }
  for (const map::DoorwayPassage& d : m.doorways()) {
    const map::RoomContour* a = m.room(d.room1_id);
    const map::RoomContour* c = m.room(d.room2_id);
    std::snprintf(line, sizeof line,
                  "  doorway %-4lld %s (%lld) <-> %s (%lld), width %.2f m, wall %.2f m%s\n",
                  static_cast<long long>(d.id), a->name.c_str(), static_cast<long long>(d.room1_id),
                  c->name.c_str(), static_cast<long long>(d.room2_id), d.width, d.depth,
                  d.open ? "" : ", CLOSED");
    out += line;
  }
  std::snprintf(line, sizeof line, "sdf: %zu x %zu cells at %.3f m (%.1f MiB)\n", m.sdf().width(),
                m.sdf().height(), m.sdf().resolution(), m.sdf().memory_bytes() / 1048576.0);
  out += line;
  return out;
}

}  // namespace snav::harness
