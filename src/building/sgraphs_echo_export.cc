#include "snav/building/sgraphs_echo_export.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "snav/map/room_contour.h"
#include "snav/sgraph/scene_writer.h"

namespace snav::building {
namespace {

std::string num(double v) { return sgraph::round_trip_number(v); }

// A rectangle: centre, unit axis u (v = u turned left), half-extents along u and v.
struct Rect {
  map::Point c;
  map::Point u{1, 0};
  double half_u = 0, half_v = 0;
  double area() const { return 4 * half_u * half_v; }
};

// The smallest rectangle holding `poly`: one of its sides lies along an edge of the hull.
Rect min_area_rect(const map::Polygon& poly) {
  map::Polygon hull;
  map::bg::convex_hull(poly, hull);
  const auto& h = hull.outer();
  Rect best;
  double best_area = INFINITY;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    const double ex = h[i + 1].x() - h[i].x(), ey = h[i + 1].y() - h[i].y();
    const double len = std::hypot(ex, ey);
    if (len < 1e-12) continue;
    const map::Point u(ex / len, ey / len);
    double lo_u = INFINITY, hi_u = -INFINITY, lo_v = INFINITY, hi_v = -INFINITY;
    for (const map::Point& p : h) {
      const double su = p.x() * u.x() + p.y() * u.y(), sv = -p.x() * u.y() + p.y() * u.x();
      lo_u = std::min(lo_u, su), hi_u = std::max(hi_u, su);
      lo_v = std::min(lo_v, sv), hi_v = std::max(hi_v, sv);
    }
    const double area = (hi_u - lo_u) * (hi_v - lo_v);
    if (area < best_area) {
      best_area = area;
      const double mu = 0.5 * (lo_u + hi_u), mv = 0.5 * (lo_v + hi_v);
      best.u = u;
      best.c = map::Point(mu * u.x() - mv * u.y(), mu * u.y() + mv * u.x());
      best.half_u = 0.5 * (hi_u - lo_u);
      best.half_v = 0.5 * (hi_v - lo_v);
    }
  }
  return best;
}

// The two planes n.p + d = 0 at c -/+ half*n, written with d <= 0 as S-Graphs does.
std::vector<sgraph::Plane> plane_pair(const Rect& r, const map::Point& n, double half,
                                      sgraph::Id& next_id) {
  std::vector<sgraph::Plane> out;
  for (double side : {-1.0, 1.0}) {
    const double px = r.c.x() + side * half * n.x(), py = r.c.y() + side * half * n.y();
    sgraph::Plane p;
    p.id = next_id++;
    p.nx = n.x();
    p.ny = n.y();
    p.d = -(n.x() * px + n.y() * py);
    if (p.d > 0) p = {p.id, -p.nx, -p.ny, 0.0, -p.d, {}};
    out.push_back(p);
  }
  return out;
}

// The room as RoomData: its rectangle's planes, |nx| largest for the x-planes.
void rect_room(sgraph::Room& room, const Rect& r, sgraph::Id& next_id) {
  const map::Point v(-r.u.y(), r.u.x());
  const bool u_is_x = std::abs(r.u.x()) >= std::abs(v.x());
  const map::Point nx_axis = u_is_x ? r.u : v, ny_axis = u_is_x ? v : r.u;
  const double hx = u_is_x ? r.half_u : r.half_v, hy = u_is_x ? r.half_v : r.half_u;
  room.x_planes = plane_pair(r, nx_axis, hx, next_id);
  room.y_planes = plane_pair(r, ny_axis, hy, next_id);
  room.length = {2 * hx, 2 * hy};
  room.center = {r.c.x(), r.c.y()};
}

std::string pose(const char* key, const sgraph::Vec2& c) {
  return std::string("    ") + key + ":\n      position: {x: " + num(c.x) + ", y: " + num(c.y) +
         ", z: 0.0}\n      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}\n";
}

void write_planes(std::ostringstream& o, const char* key,
                  const std::vector<sgraph::Plane>& planes) {
  o << "    " << key << ":" << (planes.empty() ? " []" : "") << "\n";
  for (const sgraph::Plane& p : planes)
    o << "      - {id: " << p.id << ", nx: " << num(p.nx) << ", ny: " << num(p.ny)
      << ", nz: " << num(p.nz) << ", d: " << num(p.d)
      << ", plane_orientation: {x: 0.0, y: 0.0, z: 0.0}, plane_points: [], data_source: 'bim'}\n";
}

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

SgraphsEcho export_sgraphs_echo(const sgraph::Scene& scene) {
  SgraphsEcho out;
  std::ostringstream o;
  o << "# RoomsData, as `ros2 topic echo` prints it; the doorways are in their own file.\n"
    << "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: " << scene.frame_id << "\n"
    << "rooms:\n";
  sgraph::Id next_plane = 1;
  bool named = false;
  for (const sgraph::Room& given : scene.rooms) {
    sgraph::Room room = given;
    named = named || !room.name.empty();
    if (room.has_contour()) {
      const map::Polygon poly = map::build_room_contour(room).polygon;
      const Rect r = min_area_rect(poly);
      const double area = std::abs(map::bg::area(poly));
      rect_room(room, r, next_plane);
      // A polygon inside its rectangle with the same area is the rectangle.
      if (!given.holes.empty() || std::abs(r.area() - area) > 1e-6 * r.area())
        out.notes.push_back("room " + std::to_string(room.id) + " is not a rectangle (" +
                            fixed(area) + " m^2 against its bounding rectangle's " +
                            fixed(r.area()) +
                            " m^2): written as that rectangle's planes, so the file may not "
                            "load cleanly (it can overlap a neighbour)");
    }
    o << "  - id: " << room.id << "\n    neighbour_ids: [";
    for (std::size_t k = 0; k < room.neighbour_ids.size(); ++k)
      o << (k ? ", " : "") << room.neighbour_ids[k];
    o << "]\n    room_length: {x: " << num(room.length.x) << ", y: " << num(room.length.y)
      << ", z: 0.0}\n"
      << pose("room_center", room.center) << pose("cluster_center", room.center)
      << "    cluster_array:\n      markers: []\n";
    write_planes(o, "x_planes", room.x_planes);
    write_planes(o, "y_planes", room.y_planes);
    o << "    planes: []\n";
  }
  o << "---\n";
  if (named) out.notes.push_back("room names are not part of RoomsData: left out");
  out.rooms_yaml = o.str();

  std::ostringstream d;
  d << "# Doorways of the rooms beside this file, as S-Graphs' DoorWays struct plus a width.\n"
    << (scene.doorways.empty() ? "doorways: []\n" : "doorways:\n");
  for (const sgraph::Doorway& w : scene.doorways)
    d << "  - {id: " << w.id << ", room1_id: " << w.room1_id << ", room2_id: " << w.room2_id
      << ", door_pos_w: {x: " << num(w.pos.x) << ", y: " << num(w.pos.y)
      << ", z: 0.0}, width: " << num(w.width)
      << (w.state == sgraph::DoorState::Closed ? ", state: closed" : "") << "}\n";
  out.doorways_yaml = d.str();
  return out;
}

}  // namespace snav::building
