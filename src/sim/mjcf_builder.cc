#include "snav/sim/mjcf_builder.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "snav/sim/drive_limits.h"

namespace snav::sim {
namespace {

namespace bg = boost::geometry;
using tinyxml2::XMLElement;

std::string nums(std::initializer_list<double> v) {
  std::string s;
  char b[32];
  for (double x : v) {
    std::snprintf(b, sizeof b, "%.9g", x);
    s += (s.empty() ? "" : " ") + std::string(b);
  }
  return s;
}

std::string quat_str(const std::array<double, 4>& q) { return nums({q[0], q[1], q[2], q[3]}); }
std::string yaw_quat(double yaw) { return nums({std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)}); }

std::array<double, 6> rotated_inertia(const std::array<double, 6>& in,
                                      const std::array<double, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  const double I[3][3] = {{in[0], in[3], in[4]}, {in[3], in[1], in[5]}, {in[4], in[5], in[2]}};
  double out[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) out[i][j] += R[i][k] * I[k][l] * R[j][l];
  return {out[0][0], out[1][1], out[2][2], out[0][1], out[0][2], out[1][2]};
}

XMLElement* child(XMLElement* parent, const char* tag) {
  return parent->InsertNewChildElement(tag);
}

// The collision classes: the floor and walls (1/1) touch the robot (1/3); doors (2/2)
// touch the robot but not the floor, so an open door can wait below it.
void set_class(XMLElement* g, int contype, int conaffinity) {
  g->SetAttribute("contype", contype);
  g->SetAttribute("conaffinity", conaffinity);
}

void add_robot(XMLElement* world, XMLElement* actuators, const RobotPlacement& place,
               const SceneSettings& s) {
  const RobotModel& r = *place.robot;
  std::vector<XMLElement*> elems(r.bodies.size());
  for (std::size_t k = 0; k < r.bodies.size(); ++k) {
    const RobotBody& b = r.bodies[k];
    XMLElement* parent = b.parent < 0 ? world : elems[b.parent];
    XMLElement* body = child(parent, "body");
    elems[k] = body;
    body->SetAttribute("name", mjcf::robot(b.link).c_str());
    if (b.parent < 0) {
      // The axle centre on the floor at (x, y): the root sits radius - axle height above it.
      const double c = std::cos(place.yaw), sn = std::sin(place.yaw);
      const double z = r.drive.wheel_radius - r.drive.axle_z + 0.001;
      body->SetAttribute(
          "pos", nums({place.x - c * r.drive.axle_x, place.y - sn * r.drive.axle_x, z}).c_str());
      body->SetAttribute("quat", yaw_quat(place.yaw).c_str());
      child(body, "freejoint")->SetAttribute("name", mjcf::kRobotRoot);
    } else {
      body->SetAttribute("pos", nums({b.origin.pos[0], b.origin.pos[1], b.origin.pos[2]}).c_str());
      body->SetAttribute("quat", quat_str(b.origin.quat).c_str());
    }
    if (!b.joint.empty()) {
      XMLElement* j = child(body, "joint");
      j->SetAttribute("name", b.joint.c_str());
      j->SetAttribute("type", "hinge");
      j->SetAttribute("axis", nums({b.axis[0], b.axis[1], b.axis[2]}).c_str());
      j->SetAttribute("damping", "0.001");
    }
    if (b.mass <= 0) {
      // A link without mass gets a speck at its own origin. Left to the compiler's
      // boundmass, MuJoCo 2.2.2 put the free body's gram at its world position: a TurtleBot3
      // placed 14 m from the origin carried it 14 m away and tipped over on its nose.
      XMLElement* in = child(body, "inertial");
      in->SetAttribute("pos", "0 0 0");
      in->SetAttribute("mass", "0.001");
      in->SetAttribute("diaginertia", "1e-6 1e-6 1e-6");
    } else {
      XMLElement* in = child(body, "inertial");
      in->SetAttribute("pos", nums({b.inertial_origin.pos[0], b.inertial_origin.pos[1],
                                    b.inertial_origin.pos[2]})
                                  .c_str());
      in->SetAttribute("mass", nums({b.mass}).c_str());
      // MJCF's fullinertia is in the body frame: rotate the URDF's tensor, R I R^T.
      const auto I = rotated_inertia(b.inertia, b.inertial_origin.quat);
      in->SetAttribute("fullinertia", nums({I[0], I[1], I[2], I[3], I[4], I[5]}).c_str());
    }
    for (const RobotGeom& g : b.geoms) {
      XMLElement* e = child(body, "geom");
      e->SetAttribute("name", mjcf::robot(g.name).c_str());
      e->SetAttribute("pos", nums({g.origin.pos[0], g.origin.pos[1], g.origin.pos[2]}).c_str());
      e->SetAttribute("quat", quat_str(g.origin.quat).c_str());
      switch (g.shape) {
        case GeomShape::Box:
          e->SetAttribute("type", "box");
          e->SetAttribute("size", nums({g.size[0] / 2, g.size[1] / 2, g.size[2] / 2}).c_str());
          break;
        case GeomShape::Cylinder:
          e->SetAttribute("type", "cylinder");
          e->SetAttribute("size", nums({g.size[0], g.size[1] / 2}).c_str());
          break;
        case GeomShape::Sphere:
          e->SetAttribute("type", "sphere");
          e->SetAttribute("size", nums({g.size[0]}).c_str());
          break;
      }
      e->SetAttribute("material", g.wheel ? mjcf::kWheelMaterial : mjcf::kRobotMaterial);
      e->SetAttribute("friction",
                      nums({g.wheel ? s.wheel_friction : s.body_friction, 0.005, 0.0001}).c_str());
      // MuJoCo mixes two geoms' friction by the element-wise maximum unless their priority
      // differs: without this a caster of 0.02 dragged on the floor at the floor's 1.0.
      e->SetAttribute("priority", 1);
      e->SetAttribute("mass", "0");  // inertia comes from the URDF's inertials
      e->SetAttribute("group", 2);   // the lidar's rays see group 0 only: never the robot
      set_class(e, 1, 3);
    }
  }
  const DriveLimits limits = drive_limits(r, s);
  std::vector<std::pair<std::string, std::string>> wheels;  // actuator, joint
  for (std::size_t k = 0; k < r.drive.left_joints.size(); ++k)
    wheels.emplace_back(mjcf::wheel_actuator(mjcf::kLeft, k), r.drive.left_joints[k]);
  for (std::size_t k = 0; k < r.drive.right_joints.size(); ++k)
    wheels.emplace_back(mjcf::wheel_actuator(mjcf::kRight, k), r.drive.right_joints[k]);
  for (const auto& [name, joint] : wheels) {
    XMLElement* a = child(actuators, "velocity");
    a->SetAttribute("name", name.c_str());
    a->SetAttribute("joint", joint.c_str());
    a->SetAttribute("kv", nums({limits.wheel_gain}).c_str());
    a->SetAttribute("ctrllimited", "true");
    a->SetAttribute("ctrlrange", nums({-limits.wheel_speed, limits.wheel_speed}).c_str());
    a->SetAttribute("forcelimited", "true");
    a->SetAttribute("forcerange", nums({-limits.wheel_torque, limits.wheel_torque}).c_str());
  }
}

// Boxes that tint a room's floor without spilling out of it: the room's box when it is a
// rectangle; else, between each two heights where the outline has a corner, the boxes that
// fit in the slab (a slab holds trapezoids only). The largest kTintBoxes are kept: a traced
// outline of a hundred corners should not add a hundred geoms for a tint.
std::vector<map::Box> tint_boxes(const map::RoomContour& r) {
  if (std::abs(bg::area(r.box) - r.area) < 1e-9 * std::max(1.0, r.area)) return {r.box};
  constexpr std::size_t kTintBoxes = 24;
  std::vector<double> ys;
  auto add_heights = [&](const auto& ring) {
    for (const map::Point& p : ring) ys.push_back(p.y());
  };
  add_heights(r.polygon.outer());
  for (const auto& inner : r.polygon.inners()) add_heights(inner);
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end(), [](double a, double b) { return b - a < 1e-6; }),
           ys.end());
  std::vector<map::Box> out;
  const double x0 = r.box.min_corner().x() - 1, x1 = r.box.max_corner().x() + 1;
  for (std::size_t k = 0; k + 1 < ys.size(); ++k) {
    const double y0 = ys[k], y1 = ys[k + 1];
    if (y1 - y0 < 1e-3) continue;
    std::vector<map::Polygon> pieces;
    bg::intersection(r.polygon, map::rectangle(x0, y0, x1, y1), pieces);
    for (const map::Polygon& piece : pieces) {
      // The trapezoid's sides at its bottom and top; the box spans what both have.
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (const map::Point& p : piece.outer())
        for (int e = 0; e < 2; ++e)
          if (std::abs(p.y() - (e ? y1 : y0)) < 1e-6) {
            lo[e] = std::min(lo[e], p.x());
            hi[e] = std::max(hi[e], p.x());
          }
      const double a = std::max(lo[0], lo[1]), b = std::min(hi[0], hi[1]);
      if (b - a > 1e-3) out.emplace_back(map::Point(a, y0), map::Point(b, y1));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const map::Box& a, const map::Box& b) {
    return bg::area(a) > bg::area(b);
  });
  if (out.size() > kTintBoxes) out.resize(kTintBoxes);
  return out;
}

}  // namespace

void SceneSettings::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("scene setting ") + what);
  };
  need(std::isfinite(wall_height) && wall_height > 0.1 && wall_height < 100,
       "wall_height must be in (0.1, 100) m");
  need(std::isfinite(wall_thickness) && wall_thickness > 0.001 && wall_thickness < 5,
       "wall_thickness must be in (0.001, 5) m");
  need(std::isfinite(timestep) && timestep >= 1e-5 && timestep <= 0.05,
       "timestep must be in [1e-5, 0.05] s");
  need(std::isfinite(wheel_kv) && wheel_kv >= 0, "wheel_kv must be >= 0 (0: from the robot)");
  need(integrator == "implicit" || integrator == "Euler" || integrator == "RK4",
       "integrator must be implicit, Euler or RK4");
  need(std::isfinite(wheel_torque) && wheel_torque >= 0, "wheel_torque must be >= 0 (0: from the robot)");
  need(std::isfinite(wheel_speed) && wheel_speed >= 0, "wheel_speed must be >= 0 (0: from the robot)");
  need(std::isfinite(wheel_friction) && wheel_friction > 0, "wheel_friction must be > 0");
  need(std::isfinite(body_friction) && body_friction >= 0, "body_friction must be >= 0");
}

double door_open_z(const SceneSettings& s) { return -0.5 * s.wall_height - 1.0; }

std::string build_mjcf(const map::GlobalMap& m, const SceneSettings& s,
                       const std::optional<RobotPlacement>& robot) {
  s.validate();
  tinyxml2::XMLDocument doc;
  XMLElement* root = doc.NewElement("mujoco");
  doc.InsertFirstChild(root);
  root->SetAttribute("model", mjcf::kModel);
  XMLElement* compiler = child(root, "compiler");
  compiler->SetAttribute("angle", "radian");
  compiler->SetAttribute("boundmass", "0.001");
  compiler->SetAttribute("boundinertia", "1e-6");
  XMLElement* option = child(root, "option");
  option->SetAttribute("timestep", nums({s.timestep}).c_str());
  option->SetAttribute("integrator", s.integrator.c_str());
  XMLElement* size = child(root, "size");
  size->SetAttribute("nconmax", "400");
  size->SetAttribute("njmax", "1200");
  XMLElement* visual = child(root, "visual");
  XMLElement* global = child(visual, "global");
  global->SetAttribute("offwidth", "1920");
  global->SetAttribute("offheight", "1080");
  // Software GL (Mesa llvmpipe in CI) pays dearly for shadow maps and multisampling.
  XMLElement* quality = child(visual, "quality");
  quality->SetAttribute("shadowsize", "0");
  quality->SetAttribute("offsamples", "1");
  XMLElement* asset = child(root, "asset");
  XMLElement* tex = child(asset, "texture");
  tex->SetAttribute("name", mjcf::kGridTexture);
  tex->SetAttribute("type", "2d");
  tex->SetAttribute("builtin", "checker");
  tex->SetAttribute("rgb1", "0.82 0.82 0.80");
  tex->SetAttribute("rgb2", "0.74 0.74 0.72");
  tex->SetAttribute("width", "256");
  tex->SetAttribute("height", "256");
  auto material = [&](const char* name, const char* rgba, const char* texture = nullptr) {
    XMLElement* e = child(asset, "material");
    e->SetAttribute("name", name);
    e->SetAttribute("rgba", rgba);
    if (texture) {
      e->SetAttribute("texture", texture);
      e->SetAttribute("texrepeat", "8 8");
    }
  };
  material(mjcf::kFloorMaterial, "1 1 1 1", mjcf::kGridTexture);
  material(mjcf::kWallMaterial, "0.55 0.58 0.62 1");
  material(mjcf::kDoorMaterial, "0.85 0.15 0.12 1");
  material(mjcf::kRoomMaterial, "0.35 0.65 0.40 0.25");
  material(mjcf::kRobotMaterial, "0.15 0.35 0.80 1");
  material(mjcf::kWheelMaterial, "0.12 0.12 0.12 1");

  XMLElement* world = child(root, "worldbody");
  const map::Box& b = m.bounds();
  const double cx = 0.5 * (b.min_corner().x() + b.max_corner().x()),
               cy = 0.5 * (b.min_corner().y() + b.max_corner().y());
  const double hx = 0.5 * (b.max_corner().x() - b.min_corner().x()) + 2,
               hy = 0.5 * (b.max_corner().y() - b.min_corner().y()) + 2;
  XMLElement* light = child(world, "light");
  light->SetAttribute("name", mjcf::kSun);
  light->SetAttribute("directional", "true");
  light->SetAttribute("pos", nums({cx, cy, 20}).c_str());
  light->SetAttribute("dir", "0.2 0.3 -1");
  light->SetAttribute("diffuse", "0.7 0.7 0.7");
  light->SetAttribute("castshadow", "false");
  XMLElement* floor = child(world, "geom");
  floor->SetAttribute("name", mjcf::kFloor);
  floor->SetAttribute("type", "plane");
  floor->SetAttribute("pos", nums({cx, cy, 0}).c_str());
  floor->SetAttribute("size", nums({hx, hy, 0.1}).c_str());
  floor->SetAttribute("material", mjcf::kFloorMaterial);
  floor->SetAttribute("friction", "1 0.005 0.0001");
  set_class(floor, 1, 1);

  // Static geoms go into static bodies, one per square tile of the map (walls cut to at most
  // half a tile), and every pair of static bodies whose boxes could ever overlap is excluded
  // from collision. MuJoCo 2.2.2 pairs the world body with every other body, and any two
  // bodies whose boxes overlap, then tests each geom of one against each of the other before
  // it filters static pairs: with every wall in the world body a 60 s rollout took 14 s at 64
  // rooms and grew with walls x doors. Now the robot meets the tiles it is in.
  constexpr double kTile = 16.0;  // metres: of 4, 8, 16 and 1000, the fastest on a 1,024-room grid
  using Tile = std::pair<long, long>;
  // A static body and the sphere that holds every geom's bounding sphere in it.
  struct Static {
    std::string name;
    XMLElement* body = nullptr;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    void add(double x, double y, double z, double rbound) {
      const double c[3] = {x, y, z};
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], c[i] - rbound);
        hi[i] = std::max(hi[i], c[i] + rbound);
      }
    }
    double centre(int i) const { return 0.5 * (lo[i] + hi[i]); }
    double radius() const {
      return 0.5 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                             (hi[2] - lo[2]) * (hi[2] - lo[2]));
    }
  };
  std::map<Tile, Static> tiles;
  // The tile body for a geom centred at (x, y, z) with bounding radius `rbound`.
  auto static_geom = [&](double x, double y, double z, double rbound) {
    const Tile key{std::lround(std::floor((x - b.min_corner().x()) / kTile)),
                   std::lround(std::floor((y - b.min_corner().y()) / kTile))};
    Static& t = tiles[key];
    if (!t.body) {
      t.name = mjcf::tile_body(key.first, key.second);
      t.body = child(world, "body");
      t.body->SetAttribute("name", t.name.c_str());
    }
    t.add(x, y, z, rbound);
    return child(t.body, "geom");
  };
  auto box_radius = [](double hx, double hy, double hz) {
    return std::sqrt(hx * hx + hy * hy + hz * hz);
  };

  for (const map::RoomContour& r : m.rooms()) {
    // The room tinted, a visual aid (the contour itself lies in the walls): its box, or for
    // a room of another shape the boxes that fit in its horizontal slabs.
    bool named = false;
    for (const map::Box& b : tint_boxes(r)) {
      const double hx = 0.5 * (b.max_corner().x() - b.min_corner().x()),
                   hy = 0.5 * (b.max_corner().y() - b.min_corner().y());
      const double cx = b.min_corner().x() + hx, cy = b.min_corner().y() + hy;
      XMLElement* g = static_geom(cx, cy, 0.003, box_radius(hx, hy, 0.0005));
      if (!named) g->SetAttribute("name", mjcf::room_geom(r.id, r.name).c_str());
      named = true;
      g->SetAttribute("type", "box");
      // Clear of the floor: no z-fighting.
      g->SetAttribute("pos", nums({cx, cy, 0.003}).c_str());
      g->SetAttribute("size", nums({hx, hy, 0.0005}).c_str());
      g->SetAttribute("material", mjcf::kRoomMaterial);
      g->SetAttribute("group", 1);
      set_class(g, 0, 0);
    }
  }

  // Walls: the boundary of rooms joined by every doorway's passage (closed ones included, so
  // each has an opening for its door body to fill).
  std::vector<const map::Polygon*> parts;
  for (const map::RoomContour& r : m.rooms()) parts.push_back(&r.polygon);
  for (const map::DoorwayPassage& d : m.doorways()) parts.push_back(&d.polygon);
  const map::MultiPolygon all = map::union_of(parts);
  int k = 0;
  const double t = s.wall_thickness;
  auto wall = [&](const map::Point& a, const map::Point& b, bool extend_a, bool extend_b) {
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double len = std::hypot(dx, dy);
    if (len < 1e-6) return;
    const double ux = dx / len, uy = dy / len;
    // Rings run with the free space on their right: the outside is on the left.
    const double ox = -uy, oy = ux;
    // Past a convex corner a wall runs on by half its thickness, as whole walls do, so the
    // corner has no seam to slip into; past a reflex corner (an L's inner corner, a door's
    // jamb) that would stand in the free space, and the next wall closes the corner anyway.
    const double s0 = extend_a ? -t / 2 : 0.0, s1 = len + (extend_b ? t / 2 : 0.0);
    const int pieces = static_cast<int>(std::ceil((s1 - s0) / (0.5 * kTile)));
    const double piece = (s1 - s0) / pieces;
    for (int i = 0; i < pieces; ++i) {
      // Inner joints overlap by the thickness; the ends stay where they were put.
      const double lo = s0 + i * piece - (i > 0 ? t / 2 : 0.0),
                   hi = s0 + (i + 1) * piece + (i + 1 < pieces ? t / 2 : 0.0);
      const double mid = 0.5 * (lo + hi);
      const double px = a.x() + mid * ux + ox * t / 2, py = a.y() + mid * uy + oy * t / 2;
      const double hx = 0.5 * (hi - lo), hy = t / 2, hz = s.wall_height / 2;
      XMLElement* g = static_geom(px, py, hz, box_radius(hx, hy, hz));
      g->SetAttribute("name", mjcf::wall_geom(k++).c_str());
      g->SetAttribute("type", "box");
      g->SetAttribute("pos", nums({px, py, hz}).c_str());
      g->SetAttribute("quat", yaw_quat(std::atan2(dy, dx)).c_str());
      g->SetAttribute("size", nums({hx, hy, hz}).c_str());
      g->SetAttribute("material", mjcf::kWallMaterial);
      set_class(g, 1, 1);
    }
  };
  auto ring_walls = [&](const map::Polygon::ring_type& ring) {
    const std::size_t n = ring.size() - 1;  // closed: the last point repeats the first
    if (n < 3) return;
    // Convex for the free space: the ring turns right there (the free space on its right).
    auto convex = [&](std::size_t v) {
      const map::Point &p = ring[(v + n - 1) % n], &q = ring[v], &r = ring[(v + 1) % n];
      return (q.x() - p.x()) * (r.y() - q.y()) - (q.y() - p.y()) * (r.x() - q.x()) < 0;
    };
    for (std::size_t v = 0; v < n; ++v) wall(ring[v], ring[v + 1], convex(v), convex((v + 1) % n));
  };
  for (const map::Polygon& poly : all) {
    ring_walls(poly.outer());
    for (const auto& inner : poly.inners()) ring_walls(inner);
  }

  // Doors: a mocap body for each door that can move; a static geom for a doorway shut for good.
  std::vector<Static> doors;
  for (const map::DoorwayPassage& d : m.doorways()) {
    const bool movable = !s.door_bodies || s.door_bodies->count(d.id);
    if (!movable && d.open) continue;  // an open doorway that stays open: nothing to add
    const double ax = d.jamb1b.x() - d.jamb1a.x(), ay = d.jamb1b.y() - d.jamb1a.y();
    const double mx = 0.5 * (d.mouth1.x() + d.mouth2.x()), my = 0.5 * (d.mouth1.y() + d.mouth2.y());
    const double hx = d.width / 2, hy = std::max(0.025, d.depth / 2), hz = s.wall_height / 2;
    const std::string name = mjcf::door(d.id);
    XMLElement* g = nullptr;
    if (movable) {
      Static door;
      door.name = name;
      door.body = child(world, "body");
      door.body->SetAttribute("name", name.c_str());
      door.body->SetAttribute("mocap", "true");
      door.body->SetAttribute("pos", nums({mx, my, d.open ? door_open_z(s) : hz}).c_str());
      door.body->SetAttribute("quat", yaw_quat(std::atan2(ay, ax)).c_str());
      // Where it can be: from below the floor to the opening.
      door.add(mx, my, door_open_z(s), box_radius(hx, hy, hz));
      door.add(mx, my, hz, box_radius(hx, hy, hz));
      g = child(door.body, "geom");
      doors.push_back(std::move(door));
    } else {
      g = static_geom(mx, my, hz, box_radius(hx, hy, hz));
      g->SetAttribute("pos", nums({mx, my, hz}).c_str());
      g->SetAttribute("quat", yaw_quat(std::atan2(ay, ax)).c_str());
    }
    g->SetAttribute("name", name.c_str());
    g->SetAttribute("type", "box");
    g->SetAttribute("size", nums({hx, hy, hz}).c_str());
    g->SetAttribute("material", mjcf::kDoorMaterial);
    set_class(g, 2, 2);
  }

  // Excluded: the world body with every static body, and two static bodies whenever their
  // boxes could overlap in the frame MuJoCo's broadphase picks (any rotation): a box of a
  // body held in a sphere of radius R stays within R of its centre on every axis, so two
  // spheres farther apart than sqrt(3) (R1 + R2) never overlap on all three.
  XMLElement* contact = child(root, "contact");
  auto exclude = [&](const std::string& a, const std::string& b2) {
    XMLElement* e = child(contact, "exclude");
    e->SetAttribute("body1", a.c_str());
    e->SetAttribute("body2", b2.c_str());
  };
  auto may_meet = [](const Static& p, const Static& q) {
    double d2 = 0;
    for (int i = 0; i < 3; ++i) d2 += (p.centre(i) - q.centre(i)) * (p.centre(i) - q.centre(i));
    const double reach = std::sqrt(3.0) * (p.radius() + q.radius());
    return d2 <= reach * reach;
  };
  std::vector<const Static*> statics;
  for (const auto& [key, tile] : tiles) statics.push_back(&tile);
  for (const Static& door : doors) statics.push_back(&door);
  for (std::size_t i = 0; i < statics.size(); ++i) {
    exclude(mjcf::kWorldBody, statics[i]->name);
    for (std::size_t j = i + 1; j < statics.size(); ++j)
      if (i < tiles.size() && may_meet(*statics[i], *statics[j]))  // door pairs: one geom each
        exclude(statics[i]->name, statics[j]->name);
  }

  XMLElement* actuators = child(root, "actuator");
  if (robot && robot->robot) add_robot(world, actuators, *robot, s);

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace snav::sim
