#include "snav/sgraph/scene_writer.h"

#include <charconv>
#include <cstdio>
#include <sstream>

namespace snav::sgraph {
namespace {

std::string num(double v) { return round_trip_number(v); }

void write_planes(std::ostringstream& o, const char* key, const std::vector<Plane>& planes) {
  if (planes.empty()) {
    o << "    " << key << ": []\n";
    return;
  }
  o << "    " << key << ":\n";
  for (const Plane& p : planes)
    o << "      - {id: " << p.id << ", nx: " << num(p.nx) << ", ny: " << num(p.ny)
      << ", nz: " << num(p.nz) << ", d: " << num(p.d) << "}\n";
}

// Names are written as double-quoted YAML scalars, escaped (quotes, backslashes and control
// characters), so that any name reads back.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", static_cast<unsigned char>(c));
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void write_outline(std::ostringstream& o, const std::vector<Vec2>& ring) {
  o << "[";
  for (std::size_t k = 0; k < ring.size(); ++k)
    o << (k ? ", " : "") << "[" << num(ring[k].x) << ", " << num(ring[k].y) << "]";
  o << "]";
}

}  // namespace

std::string round_trip_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string scene_to_yaml(const Scene& s, const std::string& comment) {
  std::ostringstream o;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) o << "# " << line << "\n";
  o << "header: {frame_id: " << quoted(s.frame_id) << "}\n"
    << "default_door_width: " << num(s.default_door_width) << "\n"
    << "wall_height: " << num(s.wall_height) << "\n"
    << "rooms:\n";
  for (const Room& r : s.rooms) {
    o << "  - id: " << r.id << "\n";
    if (!r.name.empty()) o << "    name: " << quoted(r.name) << "\n";
    o << "    neighbour_ids: [";
    for (std::size_t k = 0; k < r.neighbour_ids.size(); ++k)
      o << (k ? ", " : "") << r.neighbour_ids[k];
    o << "]\n";
    if (!r.has_contour())
      o << "    room_length: {x: " << num(r.length.x) << ", y: " << num(r.length.y) << ", z: 0}\n";
    if (r.center_given)
      o << "    room_center:\n"
        << "      position: {x: " << num(r.center.x) << ", y: " << num(r.center.y) << ", z: 0}\n"
        << "      orientation: {x: 0, y: 0, z: 0, w: 1}\n";
    if (r.has_contour()) {
      o << "    contour: ";
      write_outline(o, r.contour);
      o << "\n";
      if (!r.holes.empty()) {
        o << "    holes:\n";
        for (const auto& h : r.holes) {
          o << "      - ";
          write_outline(o, h);
          o << "\n";
        }
      }
      continue;
    }
    write_planes(o, "x_planes", r.x_planes);
    write_planes(o, "y_planes", r.y_planes);
  }
  o << (s.doorways.empty() ? "doorways: []\n" : "doorways:\n");
  for (const Doorway& d : s.doorways)
    o << "  - {id: " << d.id << ", room1_id: " << d.room1_id << ", room2_id: " << d.room2_id
      << ", door_pos_w: {x: " << num(d.pos.x) << ", y: " << num(d.pos.y)
      << ", z: 0}, width: " << num(d.width)
      << (d.state == DoorState::Closed ? ", state: closed" : "") << "}\n";
  return o.str();
}

}  // namespace snav::sgraph
