#include "snav/building/wall_plan_import.h"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

#include "building/door_room_ids.h"
#include "building/plan_solid.h"
#include "snav/building/import_svg.h"
#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

using sgraph::SceneError;

constexpr double kFrameMargin = 1.0;      // metres of outside around the plan
constexpr double kProbeStep = 0.01;       // metres between a door probe's samples
constexpr double kNegligibleArea = 0.01;  // m^2; pockets in the walls, not worth reporting
constexpr double kHullInset = 0.05;       // metres; the noise of outer walls' faces is thinner

std::string fixed(double v, int digits = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string at_text(const map::Point& p) { return "(" + fixed(p.x()) + ", " + fixed(p.y()) + ")"; }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("wall plan setting " + what);
}

enum class Status { Room, Sliver, TooSmall, Open };

struct Region {
  map::Polygon poly;
  map::Box box;
  double area = 0;
  Status status = Status::Room;
};

// How thick a region is: a strip's width, for any shape.
double strip_width(const map::Polygon& p) {
  const double perimeter = map::bg::perimeter(p);
  return perimeter > 0 ? 2.0 * std::abs(map::bg::area(p)) / perimeter : 0.0;
}

// The part of `bay`'s outline that lies on the building's convex hull: its mouth.
double mouth_length(const map::Polygon& bay, const map::Polygon& hull) {
  double mouth = 0;
  const auto& r = bay.outer();
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const map::Point mid(0.5 * (r[i].x() + r[i + 1].x()), 0.5 * (r[i].y() + r[i + 1].y()));
    double d = 1e9;
    const auto& h = hull.outer();
    for (std::size_t k = 0; k + 1 < h.size(); ++k)
      d = std::min(d, map::bg::distance(mid, map::Segment(h[k], h[k + 1])));
    if (d < 1e-4) mouth += map::bg::distance(r[i], r[i + 1]);
  }
  return mouth;
}

// A convex polygon with each edge moved in by `d`.
map::Polygon inset(const map::Polygon& convex, double d) {
  map::Polygon out = convex;
  const auto& r = convex.outer();
  const double sign = map::bg::area(convex) >= 0 ? 1 : -1;  // clockwise: inside on the right
  for (std::size_t i = 0; i + 1 < r.size() && !map::bg::is_empty(out); ++i) {
    const double ex = r[i + 1].x() - r[i].x(), ey = r[i + 1].y() - r[i].y(), l = std::hypot(ex, ey);
    if (l < 1e-12) continue;
    const double nx = sign * ey / l, ny = -sign * ex / l;  // inward normal
    out = map::clip_to_half_plane(out, {nx, ny, -(nx * r[i].x() + ny * r[i].y()) - d});
  }
  return out;
}

// A ring's corners without those within `tol` of the line through their neighbours (and
// without repeats): the corners a room has, not the jogs of its walls' noise.
std::vector<map::Point> without_collinear(const std::vector<map::Point>& closed, double tol) {
  std::vector<map::Point> pts(closed.begin(), closed.end());
  if (pts.size() > 1 && map::bg::equals(pts.front(), pts.back())) pts.pop_back();
  for (bool changed = true; changed && pts.size() > 3;) {
    changed = false;
    for (std::size_t i = 0; i < pts.size() && pts.size() > 3;) {
      const map::Point& prev = pts[(i + pts.size() - 1) % pts.size()];
      const map::Point& next = pts[(i + 1) % pts.size()];
      if (map::bg::distance(pts[i], map::closest_on_segment(pts[i], prev, next)) < tol) {
        pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      } else {
        ++i;
      }
    }
  }
  return pts;
}

std::vector<sgraph::Vec2> to_vec2(const std::vector<map::Point>& pts) {
  std::vector<sgraph::Vec2> out;
  for (const map::Point& p : pts) out.push_back({p.x(), p.y()});
  return out;
}

map::Polygon polygon_of(const std::vector<map::Point>& outer,
                        const std::vector<std::vector<map::Point>>& holes) {
  map::Polygon p;
  p.outer().assign(outer.begin(), outer.end());
  for (const auto& h : holes) p.inners().emplace_back(h.begin(), h.end());
  map::bg::correct(p);
  return p;
}

// The region's outline as a room: noise corners removed, unless that breaks the polygon.
sgraph::Room contour_room(const map::Polygon& poly, double tol) {
  std::vector<map::Point> outer =
      without_collinear({poly.outer().begin(), poly.outer().end()}, tol);
  std::vector<std::vector<map::Point>> holes;
  for (const auto& h : poly.inners()) holes.push_back(without_collinear({h.begin(), h.end()}, tol));
  if (!map::bg::is_valid(polygon_of(outer, holes))) {
    outer = without_collinear({poly.outer().begin(), poly.outer().end()}, 1e-9);
    holes.clear();
    for (const auto& h : poly.inners())
      holes.push_back(without_collinear({h.begin(), h.end()}, 1e-9));
  }
  sgraph::Room room;
  room.contour = to_vec2(outer);
  for (const auto& h : holes) room.holes.push_back(to_vec2(h));
  room.center_given = false;
  return room;
}

// Half the opening the nearest edge of `room` can hold about the foot of `q` on it.
double half_fit(const map::Polygon& room, const map::Point& q) {
  const auto& r = room.outer();
  double best = 1e18, fit = 0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const double d = map::bg::distance(q, map::Segment(r[i], r[i + 1]));
    if (d < best) {
      best = d;
      const double len = map::bg::distance(r[i], r[i + 1]);
      const double s = map::bg::distance(r[i], map::closest_on_segment(q, r[i], r[i + 1]));
      fit = std::min(s, len - s);
    }
  }
  return fit;
}

// Where a door's probe lands: a region's index, or one of these.
constexpr long kOutside = -1, kNothing = -2;

class Probe {
 public:
  Probe(const std::vector<Region>& regions, const map::Polygon& outside)
      : regions_(regions), outside_(outside) {
    std::vector<Entry> boxes;
    for (std::size_t k = 0; k < regions.size(); ++k)
      if (regions[k].status != Status::Sliver) boxes.emplace_back(regions[k].box, k);
    tree_ = Tree(boxes.begin(), boxes.end());
  }

  // The first room-like region (or the outside) along `dir` from `from`, past `skip`
  // metres of the door itself, within `reach`; wall and slivers are passed over.
  long along(const map::Point& from, const map::Point& dir, double skip, double reach) const {
    std::vector<std::size_t> near;
    for (double s = skip + kProbeStep; s <= skip + reach + 1e-9; s += kProbeStep) {
      const map::Point p(from.x() + dir.x() * s, from.y() + dir.y() * s);
      // The regions whose box holds p (an R-tree of the boxes), in their order.
      near.clear();
      tree_.query(
          map::bg::index::intersects(p),
          boost::make_function_output_iterator([&](const Entry& e) { near.push_back(e.second); }));
      std::sort(near.begin(), near.end());
      for (std::size_t k : near)
        if (map::bg::covered_by(p, regions_[k].poly)) return static_cast<long>(k);
      if (map::bg::covered_by(p, outside_)) return kOutside;
    }
    return kNothing;
  }

 private:
  using Entry = std::pair<map::Box, std::size_t>;
  using Tree = map::bg::index::rtree<Entry, map::bg::index::rstar<16>>;
  const std::vector<Region>& regions_;
  const map::Polygon& outside_;
  Tree tree_;
};

// The regions the walls enclose (rooms, slivers, the too small), then the rooms open to the
// outside, found as bays of it; in a stable order. Throws SceneError when there are none.
struct Regions {
  std::vector<Region> list;
  map::Polygon outside;
  std::vector<map::Polygon> kept_open;  // bays kept as rooms (keep_open)
};

Regions enclosed_regions(const PlanSolid& plan, const WallPlanSettings& st,
                         const sgraph::SourceLocation& file) {
  const map::MultiPolygon& solid = plan.solid;
  map::MultiPolygon free;
  map::Polygon hull;
  const map::Box env = map::bg::return_envelope<map::Box>(solid);
  const map::Polygon around =
      map::rectangle(env.min_corner().x() - kFrameMargin, env.min_corner().y() - kFrameMargin,
                     env.max_corner().x() + kFrameMargin, env.max_corner().y() + kFrameMargin);
  free = plan.grid.difference(around, solid);
  map::bg::convex_hull(solid, hull);
  const double expected = map::bg::area(around) - std::abs(map::bg::area(solid));
  if (std::abs(std::abs(map::bg::area(free)) - expected) > 1e-6 * map::bg::area(around))
    throw SceneError(file, "", "the walls' boxes could not be combined into one plan",
                     "check the walls' coordinates");
  const double frame_min_x = env.min_corner().x() - kFrameMargin;

  Regions out;
  std::vector<Region>& regions = out.list;
  map::Polygon& outside = out.outside;
  auto add_region = [&](const map::Polygon& p, Status inside_status) {
    if (std::abs(map::bg::area(p)) < kNegligibleArea) return;
    Region r{p, map::bg::return_envelope<map::Box>(p), std::abs(map::bg::area(p)), inside_status};
    if (strip_width(p) < st.sliver_thickness)
      r.status = Status::Sliver;
    else if (r.area < st.min_room_area)
      r.status = Status::TooSmall;
    regions.push_back(r);
  };
  // The frame's corners lie on the overlay's grid, a fraction of a micrometre off: the outside
  // is the region that reaches into the frame's margin.
  for (const map::Polygon& p : free) {
    if (map::bg::return_envelope<map::Box>(p).min_corner().x() <= frame_min_x + 0.5 * kFrameMargin)
      outside = p;
    else
      add_region(p, Status::Room);
  }
  // A room whose outer wall has a gap is part of the outside: find it as a bay of the
  // outside within the building's hull whose mouth is a small part of its outline. The hull
  // is taken in a little, so that the thin gaps along the outer walls' faces (their noise)
  // are not bays.
  hull = inset(hull, kHullInset);
  const map::MultiPolygon bays =
      map::bg::is_empty(hull) ? map::MultiPolygon{} : plan.grid.intersection({outside}, hull);
  for (const map::Polygon& bay : bays) {
    const bool room_like =
        std::abs(map::bg::area(bay)) >= st.min_room_area && strip_width(bay) >= st.sliver_thickness;
    if (!room_like ||
        mouth_length(bay, hull) > st.open_mouth_ratio * map::bg::perimeter(bay.outer()))
      continue;
    add_region(bay, st.keep_open ? Status::Room : Status::Open);
    if (st.keep_open) out.kept_open.push_back(bay);
  }
  if (regions.empty())
    throw SceneError(file, "", "the walls enclose no region",
                     "check that the outer walls meet at the corners");
  // Stable order: by the lower-left of each region.
  std::stable_sort(regions.begin(), regions.end(), [](const Region& a, const Region& b) {
    const double ay = std::round(a.box.min_corner().y() * 100),
                 by = std::round(b.box.min_corner().y() * 100);
    if (ay != by) return ay < by;
    return a.box.min_corner().x() < b.box.min_corner().x();
  });
  return out;
}

struct Door {
  Element e;          // in the plan's frame; thickness defaulted for a bare face
  map::Point center;  // of its box, in the plan's frame
  map::Point at;      // the same in the map frame
};

}  // namespace

void WallPlanSettings::validate() const {
  require(std::isfinite(min_room_area) && min_room_area > 0 && min_room_area <= 1e4,
          "min_room_area must be in (0, 1e4] m^2");
  require(std::isfinite(sliver_thickness) && sliver_thickness >= 0 && sliver_thickness <= 5,
          "sliver_thickness must be in [0, 5] m");
  require(std::isfinite(door_probe) && door_probe > kProbeStep && door_probe <= 5,
          "door_probe must be in (0.01, 5] m");
  require(std::isfinite(open_mouth_ratio) && open_mouth_ratio >= 0 && open_mouth_ratio < 1,
          "open_mouth_ratio must be in [0, 1)");
  require(std::isfinite(close_gap) && close_gap >= 0 && close_gap <= 0.2,
          "close_gap must be in [0, 0.2] m");
  require(std::isfinite(simplify_tolerance) && simplify_tolerance >= 0 && simplify_tolerance <= 0.1,
          "simplify_tolerance must be in [0, 0.1] m");
  pairing.validate();
}

ImportResult import_wall_plan(const std::vector<Element>& elements, const WallPlanSettings& st,
                              SourceKind kind, const std::string& source) {
  st.validate();
  ImportResult res;
  res.kind = kind;
  res.source = source;
  res.scene.source = source;
  const sgraph::SourceLocation file{source, 0};

  const PairedWalls walls = pair_faces(elements, st.pairing);
  if (walls.paired + walls.unpaired > 0)
    res.notes.push_back(std::to_string(walls.paired) + " wall faces paired into walls, " +
                        std::to_string(walls.unpaired) + " without a partner given " +
                        fixed(st.pairing.default_thickness) + " m behind them");
  if (walls.walls.empty())
    throw SceneError(file, "", "the plan has no walls", "give the plan's walls");
  const PlanFrame frame(walls.walls);
  std::vector<Element> boxes;  // walls and doors, in the plan's frame
  for (const Element& w : walls.walls) boxes.push_back(frame.to_local(w));
  std::vector<Door> doors;
  for (const Element& e : elements) {
    if (e.type != Element::Type::Door) continue;
    Door d{frame.to_local(e), {}, {}};
    if (d.e.is_face()) d.e.thickness = st.pairing.default_thickness;
    d.center = element_center(d.e);
    d.at = frame.to_world(d.center);
    boxes.push_back(d.e);
    doors.push_back(d);
  }

  // The free space with every door closed: a frame around the plan minus walls and doors.
  const PlanSolid solid = plan_solid(boxes, st.close_gap, kFrameMargin + 1, file);
  const Regions found = enclosed_regions(solid, st, file);
  const std::vector<Region>& regions = found.list;
  for (const map::Polygon& bay : found.kept_open)
    res.notes.push_back("the region of " + fixed(std::abs(map::bg::area(bay))) + " m^2 at " +
                        at_text(frame.to_world(map::interior_point(bay))) +
                        " is open to the outside (a gap in the outer wall); kept as a room");

  // Each door joins the regions its probes reach on its two sides.
  const Probe probe(regions, found.outside);
  std::vector<DoorLink> links;
  std::vector<const Door*> linked;
  for (const Door& d : doors) {
    const double skip = 0.5 * std::abs(d.e.thickness);
    const map::Point n = d.e.normal, back(-n.x(), -n.y());
    const long side[2] = {probe.along(d.center, n, skip, st.door_probe),
                          probe.along(d.center, back, skip, st.door_probe)};
    std::string why;
    for (long s : side) {
      if (!why.empty()) break;
      if (s == kNothing)
        why = "no room within " + fixed(st.door_probe) + " m of one of its faces";
      else if (s == kOutside)
        why = "leads outside the building";
      else if (regions[s].status == Status::Open)
        why = "leads to a region open to the outside";
      else if (regions[s].status == Status::TooSmall)
        why = "leads to a region smaller than " + fixed(st.min_room_area) + " m^2";
    }
    if (why.empty() && side[0] == side[1]) why = "has the same room on both sides";
    if (!why.empty()) {
      res.dropped_doors.push_back({d.e.label(), why, d.at});
      continue;
    }
    links.push_back(
        {static_cast<std::size_t>(side[0]), static_cast<std::size_t>(side[1]), d.e.r1, d.e.r2});
    linked.push_back(&d);
  }

  // The rooms: reached by a door, or all of them when the plan has no doors.
  std::set<std::size_t> reached;
  for (const DoorLink& l : links) reached.insert({l.a, l.b});
  std::vector<std::size_t> kept;               // region indices that become rooms
  std::map<std::size_t, std::size_t> room_of;  // region -> index in kept
  for (std::size_t k = 0; k < regions.size(); ++k) {
    const Region& r = regions[k];
    DroppedRegion::Why why = DroppedRegion::Why::Unreached;
    bool keep = false;
    switch (r.status) {
      case Status::Sliver:
        why = DroppedRegion::Why::Sliver;
        break;
      case Status::TooSmall:
        why = DroppedRegion::Why::TooSmall;
        break;
      case Status::Open:
        why = DroppedRegion::Why::OpenToOutside;
        break;
      case Status::Room:
        keep = reached.count(k) || doors.empty() || st.keep_unreached;
        break;
    }
    if (!keep) {
      res.dropped.push_back({why, frame.to_world(r.poly), r.area});
      continue;
    }
    room_of[k] = kept.size();
    kept.push_back(k);
  }
  if (doors.empty())
    res.notes.push_back("the plan has no doors: every enclosed room is kept, without doorways");

  // Doors that name no rooms (found as gaps in a plan without doors) take no part in the ids.
  auto names_rooms = [](const DoorLink& l) { return l.r1 != 0 || l.r2 != 0; };
  std::vector<DoorLink> room_links, named_links;
  for (const DoorLink& l : links) room_links.push_back({room_of[l.a], room_of[l.b], l.r1, l.r2});
  std::copy_if(room_links.begin(), room_links.end(), std::back_inserter(named_links), names_rooms);
  std::set<sgraph::Id> named;
  for (const Door& d : doors) named.insert({d.e.r1, d.e.r2});
  const RoomIds ids = assign_room_ids(kept.size(), named_links, named);

  std::vector<char> named_door(kept.size(), 0), some_door(kept.size(), 0);
  for (const DoorLink& l : named_links) named_door[l.a] = named_door[l.b] = 1;
  for (const DoorLink& l : room_links) some_door[l.a] = some_door[l.b] = 1;
  std::vector<sgraph::Room> rooms;
  std::vector<map::Polygon> outlines;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    sgraph::Room room = contour_room(frame.to_world(regions[kept[i]].poly), st.simplify_tolerance);
    room.id = ids.ids[i];
    room.where = file;
    const bool has_door = named_door[i], any_door = some_door[i];
    if (ids.fresh[i] && has_door)
      res.notes.push_back("room " + std::to_string(room.id) + " at " +
                          at_text(frame.to_world(map::interior_point(regions[kept[i]].poly))) +
                          ": its doors' r1/r2 do not agree on an id; numbered afresh");
    else if (ids.fresh[i] && !any_door && !doors.empty())
      res.notes.push_back("room " + std::to_string(room.id) + " at " +
                          at_text(frame.to_world(map::interior_point(regions[kept[i]].poly))) +
                          ": no door reaches it; kept and numbered afresh");
    rooms.push_back(room);
  }
  for (const sgraph::Room& r : rooms) {
    std::vector<map::Point> outer;
    for (const sgraph::Vec2& v : r.contour) outer.emplace_back(v.x, v.y);
    outer.push_back(outer.front());
    outlines.push_back(polygon_of(outer, {}));
  }

  std::map<sgraph::Id, std::set<sgraph::Id>> neighbours;
  for (std::size_t k = 0; k < room_links.size(); ++k) {
    const DoorLink& l = room_links[k];
    const Door& d = *linked[k];
    const sgraph::Id ia = ids.ids[l.a], ib = ids.ids[l.b];
    const bool agree = std::minmax(ia, ib) == std::minmax(l.r1, l.r2);
    if (!agree && names_rooms(l))
      res.notes.push_back(d.e.label() + " names rooms " + std::to_string(l.r1) + " and " +
                          std::to_string(l.r2) + "; the geometry joins rooms " +
                          std::to_string(std::min(ia, ib)) + " and " +
                          std::to_string(std::max(ia, ib)));
    // The opening must fit along both rooms' walls, as the map requires.
    const map::Point c = d.at;
    const double fit = 2.0 * std::min(half_fit(outlines[l.a], c), half_fit(outlines[l.b], c));
    double width = d.e.length;
    if (fit < width) {
      if (fit < sgraph::kMinDoorWidth) {
        res.dropped_doors.push_back({d.e.label(), "its opening does not fit its walls", c});
        continue;
      }
      res.notes.push_back(d.e.label() + ": opening narrowed from " + fixed(width) + " to " +
                          fixed(fit) + " m to fit its walls");
      width = fit;
    }
    sgraph::Doorway dw;
    dw.id = d.e.tag;
    // The file's order where the ids agree, so that a reader sees its own r1/r2.
    const bool swap = agree && ia != l.r1;
    dw.room1_id = swap ? ib : ia;
    dw.room2_id = swap ? ia : ib;
    dw.pos = {c.x(), c.y()};
    dw.width = width;
    dw.where = d.e.where;
    res.scene.doorways.push_back(dw);
    neighbours[ia].insert(ib);
    neighbours[ib].insert(ia);
  }
  for (sgraph::Room& r : rooms)
    r.neighbour_ids.assign(neighbours[r.id].begin(), neighbours[r.id].end());
  std::sort(rooms.begin(), rooms.end(),
            [](const sgraph::Room& a, const sgraph::Room& b) { return a.id < b.id; });
  std::sort(res.scene.doorways.begin(), res.scene.doorways.end(),
            [](const sgraph::Doorway& a, const sgraph::Doorway& b) { return a.id < b.id; });
  res.scene.rooms = std::move(rooms);
  return res;
}

std::string wall_plan_svg(const ImportResult& result, const std::vector<Element>& source,
                          const std::map<sgraph::Id, map::Point>& label_at) {
  std::vector<map::Polygon> wall_boxes, door_boxes;
  for (const Element& w : pair_faces(source).walls) wall_boxes.push_back(element_box(w));
  for (const Element& e : source)
    if (e.type == Element::Type::Door) door_boxes.push_back(element_box(e, 0.1));
  map::Box view = map::bg::make_inverse<map::Box>();
  for (const auto* set : {&wall_boxes, &door_boxes})
    for (const map::Polygon& p : *set) map::bg::expand(view, map::bg::return_envelope<map::Box>(p));
  if (wall_boxes.empty() && door_boxes.empty()) view = map::Box({0, 0}, {1, 1});
  view = map::Box({view.min_corner().x() - kFrameMargin, view.min_corner().y() - kFrameMargin},
                  {view.max_corner().x() + kFrameMargin, view.max_corner().y() + kFrameMargin});
  ImportSvg svg(view);
  svg.add_source_polygons(wall_boxes, "#999");
  svg.add_source_polygons(door_boxes, "#8b5a2b");
  svg.add_result(result, label_at);
  return svg.str();
}

}  // namespace snav::building
