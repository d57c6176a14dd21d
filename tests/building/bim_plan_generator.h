// Test support: a known floor plan (wall centre lines, doors on them, the true rooms) written
// as BIM walls JSON (boxes, or the companion's faces) and as an iS-Graphs CSV, with the
// noise real files carry (jitter, rotation, doors that leave some wall).
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "snav/map/geometry.h"
#include "snav/sgraph/scene.h"

namespace snav::building::testing {

struct WallLine {
  map::Point p, q;  // centre line
  double t = 0.15;  // thickness
  double gap = 0;   // > 0: a double wall, two walls of `t` this far apart about the line
};

struct DoorSpec {
  int wall = 0;   // index into Plan::walls
  double at = 0;  // centre, metres from the wall's p
  double width = 0.9;
  long long tag = 0;
  sgraph::Id r1 = 0, r2 = 0;  // what the file says
  sgraph::Id g1 = 0, g2 = 0;  // the rooms it truly joins (0: outside or dropped)
};

struct TruthRoom {
  sgraph::Id id = 0;
  std::vector<map::Point> centreline;  // counter-clockwise, on the walls' centre lines
  double inset = 0.075;                // half the wall thickness: the room starts here
  double minus_area = 0;               // stubs of wall standing inside it
};

struct Plan {
  std::vector<WallLine> walls;
  std::vector<DoorSpec> doors;
  std::vector<TruthRoom> rooms;
  double rotate_deg = 0;
  map::Point shift{0, 0};
  double jitter = 0;      // metres, each corner
  double door_inset = 0;  // wall left inside each end of a door's opening
  double door_skin = 0;   // wall left across the opening on one face (door box thinner)
  unsigned seed = 7;
};

struct GenElement {
  bool door = false;
  long long tag = 0;
  map::Point corner, normal;
  double length = 0, thickness = 0;
  sgraph::Id r1 = 0, r2 = 0;
};

inline map::Point rotate(const Plan& plan, const map::Point& p, bool vector = false) {
  const double a = plan.rotate_deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  const map::Point r(c * p.x() - s * p.y(), s * p.x() + c * p.y());
  return vector ? r : map::Point(r.x() + plan.shift.x(), r.y() + plan.shift.y());
}

/// The true room's free space: its centre-line polygon moved in by `inset` (rotated into the
/// plan's frame), and its area.
inline map::Polygon truth_interior(const Plan& plan, const TruthRoom& room) {
  const auto& c = room.centreline;
  const std::size_t n = c.size();
  map::Polygon poly;
  for (std::size_t i = 0; i < n; ++i) {
    // The corner where the offset lines of edges (i-1, i) and (i, i+1) meet.
    const map::Point& a = c[(i + n - 1) % n];
    const map::Point& b = c[i];
    const map::Point& d = c[(i + 1) % n];
    auto inward = [](const map::Point& from, const map::Point& to) {
      const double dx = to.x() - from.x(), dy = to.y() - from.y(), l = std::hypot(dx, dy);
      return map::Point(-dy / l, dx / l);
    };
    const map::Point n1 = inward(a, b), n2 = inward(b, d);
    const double h = room.inset;
    const map::Point p1(a.x() + n1.x() * h, a.y() + n1.y() * h);
    const map::Point p2(b.x() + n2.x() * h, b.y() + n2.y() * h);
    const double d1x = b.x() - a.x(), d1y = b.y() - a.y(), d2x = d.x() - b.x(), d2y = d.y() - b.y();
    const double den = d1x * d2y - d1y * d2x;
    const double s = ((p2.x() - p1.x()) * d2y - (p2.y() - p1.y()) * d2x) / den;
    poly.outer().push_back(rotate(plan, map::Point(p1.x() + s * d1x, p1.y() + s * d1y)));
  }
  poly.outer().push_back(poly.outer().front());
  map::bg::correct(poly);
  return poly;
}

inline double truth_area(const Plan& plan, const TruthRoom& room) {
  return std::abs(map::bg::area(truth_interior(plan, room))) - room.minus_area;
}

/// Where a door truly is and its opening's centre line direction, in the plan's frame.
inline map::Point door_center(const Plan& plan, const DoorSpec& d) {
  const WallLine& w = plan.walls[d.wall];
  const double l = map::bg::distance(w.p, w.q);
  const double ux = (w.q.x() - w.p.x()) / l, uy = (w.q.y() - w.p.y()) / l;
  return rotate(plan, map::Point(w.p.x() + ux * d.at, w.p.y() + uy * d.at));
}

/// The plan's elements: each wall cut around its doors (unless `cut_doors` is false), extended
/// by half its thickness past both ends so that walls meet, and the doors as boxes.
inline std::vector<GenElement> elements(const Plan& plan, bool cut_doors = true) {
  std::mt19937 rng(plan.seed);
  std::uniform_real_distribution<double> noise(-plan.jitter, plan.jitter);
  std::vector<GenElement> out;
  long long next_tag = 1;
  auto emit = [&](GenElement e) {
    e.corner = rotate(plan, map::Point(e.corner.x() + noise(rng), e.corner.y() + noise(rng)));
    e.normal = rotate(plan, e.normal, true);
    out.push_back(e);
  };
  for (std::size_t wi = 0; wi < plan.walls.size(); ++wi) {
    const WallLine& w = plan.walls[wi];
    const double l = map::bg::distance(w.p, w.q);
    const map::Point u((w.q.x() - w.p.x()) / l, (w.q.y() - w.p.y()) / l), n(-u.y(), u.x());
    auto point = [&](double s, double off) {
      return map::Point(w.p.x() + u.x() * s + n.x() * off, w.p.y() + u.y() * s + n.y() * off);
    };
    std::vector<std::pair<double, double>> pieces{{-w.t / 2, l + w.t / 2}};
    std::vector<const DoorSpec*> doors;
    for (const DoorSpec& d : plan.doors)
      if (d.wall == static_cast<int>(wi)) doors.push_back(&d);
    if (cut_doors) {
      for (const DoorSpec* d : doors) {
        const double a = d->at - d->width / 2 + plan.door_inset,
                     b = d->at + d->width / 2 - plan.door_inset;
        std::vector<std::pair<double, double>> next;
        for (auto [lo, hi] : pieces) {
          if (b <= lo || a >= hi) {
            next.push_back({lo, hi});
            continue;
          }
          if (a > lo) next.push_back({lo, a});
          if (b < hi) next.push_back({b, hi});
        }
        pieces = next;
      }
    }
    // A double wall: two walls of thickness t, `gap` apart about the line.
    std::vector<double> faces =
        w.gap > 0 ? std::vector<double>{w.gap / 2 + w.t, -w.gap / 2} : std::vector<double>{w.t / 2};
    for (double top : faces)
      for (auto [lo, hi] : pieces) emit({false, next_tag++, point(lo, top), n, hi - lo, w.t, 0, 0});
    const double depth = w.gap > 0 ? 2 * w.t + w.gap : w.t;
    for (const DoorSpec* d : doors) {
      const double top = depth / 2;
      emit({true, d->tag, point(d->at - d->width / 2, top), n, d->width, depth - plan.door_skin,
            d->r1, d->r2});
      if (plan.door_skin > 0 && cut_doors)  // the wall left across the opening
        emit({false, next_tag++, point(d->at - d->width / 2, -depth / 2 + plan.door_skin), n,
              d->width, plan.door_skin, 0, 0});
    }
  }
  return out;
}

inline nlohmann::json element_json(const GenElement& e) {
  nlohmann::json j = {{"type", e.door ? "door" : "wall"},
                      {"TAG", e.tag},
                      {"X-min", e.corner.x()},
                      {"Y-min", e.corner.y()},
                      {"Z-min", e.door ? 0.0 : 0.1},
                      {"X-nor", e.normal.x()},
                      {"Y-nor", e.normal.y()},
                      {"Length", e.length},
                      {"thickness", e.thickness}};
  if (e.door) {
    j["r1"] = e.r1;
    j["r2"] = e.r2;
  }
  return j;
}

/// BIM walls JSON: walls and doors as boxes.
inline std::string bim_json(const Plan& plan) {
  nlohmann::json a = nlohmann::json::array();
  for (const GenElement& e : elements(plan)) a.push_back(element_json(e));
  return a.dump(1);
}

// The two faces of a wall box: the one it is given on, and the opposite one, running back.
inline std::pair<GenElement, GenElement> faces_of(const GenElement& w) {
  GenElement a = w, b = w;
  a.thickness = b.thickness = 0;
  const map::Point t(w.normal.y(), -w.normal.x());
  b.normal = map::Point(-w.normal.x(), -w.normal.y());
  b.corner = map::Point(w.corner.x() - w.normal.x() * w.thickness + t.x() * w.length,
                        w.corner.y() - w.normal.y() * w.thickness + t.y() * w.length);
  return {a, b};
}

/// The companion file: each wall as its two faces (TAG and 9TAG, thickness ""), doors as boxes.
inline std::string bim_faces_json(const Plan& plan) {
  nlohmann::json a = nlohmann::json::array();
  for (const GenElement& e : elements(plan)) {
    if (e.door) {
      a.push_back(element_json(e));
      continue;
    }
    auto [f1, f2] = faces_of(e);
    f2.tag = std::stoll("9" + std::to_string(e.tag));
    for (const GenElement& f : {f1, f2}) {
      nlohmann::json j = element_json(f);
      j["thickness"] = "";
      a.push_back(j);
    }
  }
  return a.dump(1);
}

/// The iS-Graphs CSV: wall surfaces only, faces TAG and 100+TAG; the walls run through the
/// doors unless `cut_doors` (then they stop either side of each opening).
inline std::string is_graphs_csv(const Plan& plan, bool cut_doors = false) {
  std::ostringstream o;
  o.precision(10);
  o << "TAG,X-min,Y-min,Z-min,X-nor,Y-nor,Length,thickness\n";
  for (const GenElement& e : elements(plan, cut_doors)) {
    if (e.door) continue;
    auto [f1, f2] = faces_of(e);
    f2.tag = e.tag + 100;
    for (const GenElement& f : {f1, f2})
      o << f.tag << "," << f.corner.x() << "," << f.corner.y() << ",0.1," << f.normal.x() << ","
        << f.normal.y() << "," << f.length << ",0\n";
  }
  return o.str();
}

/// The base plan, 10 m x 8 m: rooms 1 and 2 below a wall at y = 4, an L-shaped room 3 above
/// them wrapping room 4 in the north-east corner; doors 101..104 between rooms and 105 in the
/// outer wall (it leads outside). `slant` tilts the east wall (x = 10 + slant * y).
inline Plan base_plan(double t = 0.15, double slant = 0) {
  const double s = slant;
  Plan p;
  p.walls = {{{0, 0}, {10, 0}, t},         {{10, 0}, {10 + 8 * s, 8}, t},
             {{0, 8}, {10 + 8 * s, 8}, t}, {{0, 0}, {0, 8}, t},
             {{0, 4}, {10 + 4 * s, 4}, t}, {{4, 0}, {4, 4}, t},
             {{7, 6}, {10 + 6 * s, 6}, t}, {{7, 6}, {7, 8}, t}};
  p.doors = {{5, 2.0, 0.9, 101, 1, 2, 1, 2},
             {4, 2.0, 0.9, 102, 1, 3, 1, 3},
             {4, 7.0, 1.0, 103, 2, 3, 2, 3},
             {6, 1.5, 0.8, 104, 3, 4, 3, 4},
             {0, 7.0, 1.2, 105, 2, 99, 0, 0}};
  p.rooms = {{1, {{0, 0}, {4, 0}, {4, 4}, {0, 4}}, t / 2},
             {2, {{4, 0}, {10, 0}, {10 + 4 * s, 4}, {4, 4}}, t / 2},
             {3, {{0, 4}, {10 + 4 * s, 4}, {10 + 6 * s, 6}, {7, 6}, {7, 8}, {0, 8}}, t / 2},
             {4, {{7, 6}, {10 + 6 * s, 6}, {10 + 8 * s, 8}, {7, 8}}, t / 2}};
  return p;
}

/// A grid of `cols` x `rows` rooms of `size` metres on the walls' centre lines, walls `t`
/// thick, a door of 0.9 m in the middle of every wall two rooms share (tags from 100000);
/// room (i, j) (column i from the west, row j from the south) is 1 + i + j cols.
inline Plan door_grid_plan(int cols, int rows, double size = 4.0, double t = 0.2) {
  Plan p;
  for (int j = 0; j <= rows; ++j) p.walls.push_back({{0, j * size}, {cols * size, j * size}, t});
  for (int i = 0; i <= cols; ++i) p.walls.push_back({{i * size, 0}, {i * size, rows * size}, t});
  auto id = [&](int i, int j) { return static_cast<sgraph::Id>(1 + i + j * cols); };
  long long tag = 100000;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      p.rooms.push_back({id(i, j),
                         {{i * size, j * size},
                          {(i + 1) * size, j * size},
                          {(i + 1) * size, (j + 1) * size},
                          {i * size, (j + 1) * size}},
                         t / 2});
      const double mid = (i + 0.5) * size, across = (j + 0.5) * size;
      if (i + 1 < cols)  // the wall at x = (i + 1) size, lines rows + 1 onwards
        p.doors.push_back(
            {rows + 1 + i + 1, across, 0.9, tag++, id(i, j), id(i + 1, j), id(i, j), id(i + 1, j)});
      if (j + 1 < rows)  // the wall at y = (j + 1) size
        p.doors.push_back({j + 1, mid, 0.9, tag++, id(i, j), id(i, j + 1), id(i, j), id(i, j + 1)});
    }
  return p;
}

/// A grid of `rows` x `cols` rooms drawn room by room, as BIM exports draw them: each room's
/// walls its own boxes (`t` thick, 4 m rooms at a pitch of 4 m + t), overlapping the next
/// room's at every corner, and a 0.9 m door in the middle of every wall two rooms share
/// (r1/r2: room (i, j), row i from the south, column j from the west, is 1 + i cols + j).
inline std::string room_grid_json(int rows, int cols, double t = 0.2) {
  const double pitch = 4.0 + t;
  nlohmann::json a = nlohmann::json::array();
  long long tag = 1;
  auto add = [&](bool door, double x, double y, double nx, double ny, double length,
                 sgraph::Id r1 = 0, sgraph::Id r2 = 0) {
    GenElement e{door, tag++, {x, y}, {nx, ny}, length, t, r1, r2};
    a.push_back(element_json(e));
  };
  auto id = [&](int i, int j) { return static_cast<sgraph::Id>(1 + i * cols + j); };
  for (int i = 0; i < rows; ++i)  // walls along y, at x = j pitch - t .. j pitch
    for (int j = 0; j <= cols; ++j) add(false, j * pitch, (i + 1) * pitch, 1, 0, pitch + t);
  for (int i = 0; i <= rows; ++i)  // walls along x, at y = i pitch - t .. i pitch
    for (int j = 0; j < cols; ++j) add(false, j * pitch - t, i * pitch, 0, 1, pitch + t);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j + 1 < cols; ++j)
      add(true, (j + 1) * pitch, i * pitch + 2.45, 1, 0, 0.9, id(i, j), id(i, j + 1));
  for (int i = 0; i + 1 < rows; ++i)
    for (int j = 0; j < cols; ++j)
      add(true, j * pitch + 1.55, (i + 1) * pitch, 0, 1, 0.9, id(i, j), id(i + 1, j));
  return a.dump();
}

/// The same grid as an iS-Graphs CSV: the walls as faces (two a wall, `face_thickness` each,
/// 0 for bare faces), stopping either side of each 0.9 m opening.
inline std::string room_grid_csv(int rows, int cols, double face_thickness = 0, double t = 0.2) {
  const double pitch = 4.0 + t;
  std::ostringstream o;
  o.precision(10);
  o << "TAG,X-min,Y-min,Z-min,X-nor,Y-nor,Length,thickness\n";
  long long tag = 1;
  auto face = [&](double x, double y, int nx, int ny, double length) {
    o << tag++ << "," << x << "," << y << ",0," << nx << "," << ny << "," << length << ","
      << face_thickness << "\n";
  };
  // A box [x0, x1] x [y0, y1] along y, or along x, as its two faces.
  auto along_y = [&](double x0, double x1, double y0, double y1) {
    face(x1, y1, 1, 0, y1 - y0);
    face(x0, y0, -1, 0, y1 - y0);
  };
  auto along_x = [&](double x0, double x1, double y0, double y1) {
    face(x0, y1, 0, 1, x1 - x0);
    face(x1, y0, 0, -1, x1 - x0);
  };
  for (int j = 0; j <= cols; ++j)
    for (int i = 0; i < rows; ++i) {
      const double x = j * pitch, y = i * pitch;
      if (j > 0 && j < cols) {
        along_y(x - t, x, y, y + 1.55);
        along_y(x - t, x, y + 2.45, y + 4);
      } else {
        along_y(x - t, x, y, y + 4);
      }
    }
  for (int i = 0; i <= rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double y = i * pitch, x0 = j * pitch - t,
                   x1 = j + 1 < cols ? j * pitch + 4 : cols * pitch;
      if (i > 0 && i < rows) {
        along_x(x0, j * pitch + 1.55, y - t, y);
        along_x(j * pitch + 2.45, x1, y - t, y);
      } else {
        along_x(x0, x1, y - t, y);
      }
    }
  return o.str();
}

}  // namespace snav::building::testing
