#include "snav/building/import_result.h"

#include <cmath>
#include <cstdio>

namespace snav::building {
namespace {

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double outline_area(const sgraph::Room& r) {
  map::Polygon p;
  for (const sgraph::Vec2& v : r.contour) p.outer().emplace_back(v.x, v.y);
  for (const auto& h : r.holes) {
    p.inners().emplace_back();
    for (const sgraph::Vec2& v : h) p.inners().back().emplace_back(v.x, v.y);
  }
  map::bg::correct(p);
  return std::abs(map::bg::area(p));
}

}  // namespace

std::string to_string(SourceKind k) {
  switch (k) {
    case SourceKind::BimJson:
      return "bim-json";
    case SourceKind::IsGraphsCsv:
      return "is-graphs-csv";
    case SourceKind::Occupancy:
      return "occupancy";
  }
  return "?";
}

std::string to_string(DroppedRegion::Why w) {
  switch (w) {
    case DroppedRegion::Why::OpenToOutside:
      return "open to the outside";
    case DroppedRegion::Why::Sliver:
      return "a sliver (thinner than a room)";
    case DroppedRegion::Why::TooSmall:
      return "smaller than the smallest room";
    case DroppedRegion::Why::Unreached:
      return "no doorway reaches it";
  }
  return "?";
}

std::string import_summary(const ImportResult& r) {
  std::string o = r.source + " (" + to_string(r.kind) + "): " +
                  std::to_string(r.scene.rooms.size()) + " rooms, " +
                  std::to_string(r.scene.doorways.size()) + " doorways\n";
  for (const sgraph::Room& room : r.scene.rooms)
    o += "  room " + std::to_string(room.id) + (room.name.empty() ? "" : " " + room.name) + "  " +
         fixed(room.has_contour() ? outline_area(room) : room.length.x * room.length.y, 2) +
         " m^2, " + std::to_string(room.contour.size()) + " corners" +
         (room.holes.empty() ? "" : ", " + std::to_string(room.holes.size()) + " holes") + "\n";
  for (const sgraph::Doorway& d : r.scene.doorways)
    o += "  doorway " + std::to_string(d.id) + "  rooms " + std::to_string(d.room1_id) + " <-> " +
         std::to_string(d.room2_id) + ", width " + fixed(d.width, 2) + " m at (" +
         fixed(d.pos.x, 2) + ", " + fixed(d.pos.y, 2) + ")\n";
  for (const DroppedRegion& d : r.dropped) {
    map::Point c;
    map::bg::centroid(d.outline, c);
    o += "  left out: a region of " + fixed(d.area, 2) + " m^2 near (" + fixed(c.x(), 2) + ", " +
         fixed(c.y(), 2) + "): " + to_string(d.why) + "\n";
  }
  for (const DroppedDoor& d : r.dropped_doors)
    o += "  left out: " + d.element + " at (" + fixed(d.at.x(), 2) + ", " + fixed(d.at.y(), 2) +
         "): " + d.why + "\n";
  for (const std::string& n : r.notes) o += "  note: " + n + "\n";
  return o;
}

nlohmann::json to_json(const ImportResult& r) {
  nlohmann::json rooms = nlohmann::json::array(), doors = nlohmann::json::array(),
                 dropped = nlohmann::json::array(), dropped_doors = nlohmann::json::array();
  for (const sgraph::Room& room : r.scene.rooms)
    rooms.push_back({{"id", room.id},
                     {"name", room.name},
                     {"area_m2", room.has_contour() ? outline_area(room) : 0.0},
                     {"corners", room.contour.size()},
                     {"holes", room.holes.size()}});
  for (const sgraph::Doorway& d : r.scene.doorways)
    doors.push_back({{"id", d.id},
                     {"room1_id", d.room1_id},
                     {"room2_id", d.room2_id},
                     {"pos", {d.pos.x, d.pos.y}},
                     {"width_m", d.width}});
  for (const DroppedRegion& d : r.dropped) {
    map::Point c;
    map::bg::centroid(d.outline, c);
    dropped.push_back({{"why", to_string(d.why)}, {"area_m2", d.area}, {"at", {c.x(), c.y()}}});
  }
  for (const DroppedDoor& d : r.dropped_doors)
    dropped_doors.push_back({{"element", d.element}, {"why", d.why}, {"at", {d.at.x(), d.at.y()}}});
  return {{"source", r.source},       {"kind", to_string(r.kind)},
          {"rooms", rooms},           {"doorways", doors},
          {"dropped_regions", dropped}, {"dropped_doors", dropped_doors},
          {"notes", r.notes}};
}

}  // namespace snav::building
