#include "snav/building/occupancy_import.h"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "building/cell_outline.h"
#include "building/grid_components.h"
#include "snav/building/import_svg.h"
#include "snav/map/doorway_passage.h"
#include "snav/map/map_svg.h"
#include "snav/map/room_contour.h"
#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

// Douglas-Peucker tolerances tried in turn, in cells: the first whose outline is valid wins.
constexpr double kTolerances[] = {0.75, 0.4, 0.2, 0.0};
constexpr sgraph::Id kFirstDoorwayId = 1001;
// Cells: how far from a doorway's line its rooms are cut straight (past the cell or two they
// were pulled back by, and the simplification's tolerance), and how far past the opening's
// ends the cut reaches, and how deep the sill behind the cut is filled.
constexpr double kDoorSetback = 2.5, kDoorMargin = 1.0, kDoorSill = 2.0;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// A room's cells made fit to trace: its largest 4-connected part, enclosed holes smaller than
// `max_hole_cells` filled, no two cells touching only at a corner.
std::vector<char> clean_region(std::vector<char> mask, int w, int h, double max_hole_cells) {
  std::vector<char> outside(mask.size());
  for (std::size_t k = 0; k < mask.size(); ++k) outside[k] = !mask[k];
  const Components holes = connected_components(outside, w, h, false);
  const std::vector<char> open_to_edge = touching_edge(holes, w, h);
  for (std::size_t k = 0; k < mask.size(); ++k) {
    const int id = holes.id[k];
    if (id >= 0 && !open_to_edge[id] && holes.size[id] < max_hole_cells) mask[k] = 1;
  }
  separate_corners(mask, w, h);
  const Components parts = connected_components(mask, w, h, false);
  if (parts.count() > 1) {
    const int keep = static_cast<int>(std::max_element(parts.size.begin(), parts.size.end()) -
                                      parts.size.begin());
    for (std::size_t k = 0; k < mask.size(); ++k) mask[k] = parts.id[k] == keep;
  }
  return mask;
}

// A set of cells on the part of the grid around them (one cell of margin), so that tracing
// one room costs its own size, not the map's.
struct Patch {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<char> mask;

  template <typename Index>
  Patch(const std::vector<Index>& cells, int grid_width) {
    int x1 = 0, y1 = 0;
    x0 = y0 = std::numeric_limits<int>::max();
    for (std::size_t k : cells) {
      const int x = static_cast<int>(k % grid_width), y = static_cast<int>(k / grid_width);
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
    x0 -= 1, y0 -= 1;
    w = x1 - x0 + 2, h = y1 - y0 + 2;
    mask.assign(static_cast<std::size_t>(w) * h, 0);
    for (std::size_t k : cells)
      mask[static_cast<std::size_t>(k / grid_width - y0) * w + (k % grid_width - x0)] = 1;
  }
  // The patch's rings in the grid's lattice coordinates.
  std::vector<std::vector<map::Point>> rings() const {
    std::vector<std::vector<map::Point>> out = trace_rings(mask, w, h);
    for (auto& ring : out)
      for (map::Point& p : ring) p = map::Point(p.x() + x0, p.y() + y0);
    return out;
  }
};

map::Polygon outline(const std::vector<std::vector<map::Point>>& rings, const OccupancyMap& m,
                     double tolerance, bool with_holes) {
  auto world = [&](const std::vector<map::Point>& ring) {
    map::Polygon::ring_type out;
    for (const map::Point& p : simplify_ring(ring, tolerance))
      out.push_back(m.to_world(p.x(), p.y()));
    out.push_back(out.front());
    return out;
  };
  map::Polygon poly;
  double largest = 0;
  for (const auto& ring : rings) {
    const double a = signed_area(ring);
    if (a > largest) {
      largest = a;
      poly.outer() = world(ring);
    }
  }
  if (with_holes)
    for (const auto& ring : rings)
      if (signed_area(ring) < 0) poly.inners().push_back(world(ring));
  map::bg::correct(poly);
  return poly;
}

// The outline simplified as far as stays a valid polygon.
map::Polygon valid_outline(const std::vector<std::vector<map::Point>>& rings, const OccupancyMap& m,
                           double first_tolerance) {
  map::Polygon poly;
  for (double tol : kTolerances) {
    if (tol > first_tolerance) continue;
    poly = outline(rings, m, tol, true);
    if (map::bg::is_valid(poly)) break;
  }
  return poly;
}

std::vector<sgraph::Vec2> corners_of(const map::Polygon::ring_type& ring) {
  std::vector<sgraph::Vec2> out;
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) out.push_back({ring[k].x(), ring[k].y()});
  return out;
}

// The widest opening centred at the foot of `q` on its nearest outer edge that stays on that
// edge: the map cuts the doorway into the nearest wall of each room.
double fitting_width(const map::Polygon& poly, const map::Point& q) {
  const auto& ring = poly.outer();
  double nearest = std::numeric_limits<double>::infinity(), fit = 0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    const map::Segment edge(ring[i], ring[i + 1]);
    const double d = map::bg::distance(q, edge);
    if (d >= nearest) continue;
    nearest = d;
    const double len = map::bg::distance(ring[i], ring[i + 1]);
    const double along = ((q.x() - ring[i].x()) * (ring[i + 1].x() - ring[i].x()) +
                          (q.y() - ring[i].y()) * (ring[i + 1].y() - ring[i].y())) /
                         len;
    fit = 2.0 * std::max(0.0, std::min(along, len - along));
  }
  return fit;
}

// Neighbours pulled apart: every room cell with a cell of another room among its eight
// neighbours goes, on both sides, leaving a gap of at least one cell between any two rooms.
std::vector<int> parted_labels(const LabelGrid& labels) {
  const int w = labels.width, h = labels.height;
  std::vector<int> out = labels.cells;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int a = labels.at(x, y);
      if (a == 0) continue;
      bool contact = false;
      for (int dy = -1; dy <= 1 && !contact; ++dy)
        for (int dx = -1; dx <= 1 && !contact; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int b = labels.at(nx, ny);
          contact = b != 0 && b != a;
        }
      if (contact) out[static_cast<std::size_t>(y) * w + x] = 0;
    }
  }
  return out;
}

// Room `l` cut back to a straight edge across its doorway `d`, `kDoorSetback` cells from the
// opening's line, so that the wall the map cuts the doorway into is one edge as wide as the
// opening, not a staircase of short ones (the raster turned, the walls ragged).
void square_off(map::Polygon& poly, int l, const SegmentedDoorway& d, const LabelGrid& labels,
                const OccupancyMap& m) {
  const double nx = -d.uy, ny = d.ux;
  auto label_at = [&](double gx, double gy) {
    const int x = static_cast<int>(std::floor(gx)), y = static_cast<int>(std::floor(gy));
    return x >= 0 && y >= 0 && x < labels.width && y < labels.height ? labels.at(x, y) : 0;
  };
  double side = 0;
  for (double probe : {2.0, 3.0, 4.0}) {
    if (label_at(d.gx + probe * nx, d.gy + probe * ny) == l) side = 1;
    if (label_at(d.gx - probe * nx, d.gy - probe * ny) == l) side = -1;
    if (side != 0) break;
  }
  if (side == 0) return;
  auto box = [&](double a0, double a1, double b0, double b1) {
    map::Polygon p;
    for (const auto& [a, b] : {std::pair{a0, b0}, {a1, b0}, {a1, b1}, {a0, b1}, {a0, b0}})
      p.outer().push_back(
          m.to_world(d.gx + a * d.ux + side * b * nx, d.gy + a * d.uy + side * b * ny));
    map::bg::correct(p);
    return p;
  };
  auto largest = [](const map::MultiPolygon& mp) {
    return *std::max_element(mp.begin(), mp.end(),
                             [](const map::Polygon& p, const map::Polygon& q) {
                               return map::bg::area(p) < map::bg::area(q);
                             });
  };
  // Fill a sill as wide as the opening (a speck of noise at a jamb would break the edge),
  // then cut away what lies nearer the opening's line than the setback.
  const double half = 0.5 * d.width / m.resolution;
  map::MultiPolygon filled, cut;
  map::bg::union_(poly, box(-half, half, kDoorSetback - 1.0, kDoorSetback + kDoorSill), filled);
  if (filled.empty()) return;
  map::bg::difference(largest(filled),
                      box(-half - kDoorMargin, half + kDoorMargin, -kDoorMargin, kDoorSetback),
                      cut);
  if (cut.empty()) return;
  const map::Polygon result = largest(cut);
  if (map::bg::is_valid(result) &&
      std::abs(map::bg::area(result) - map::bg::area(poly)) < 0.1 * map::bg::area(poly))
    poly = result;
}

// The room's outline as the map reads a contour room, without the map's checks and its
// inside point (the map checks the whole scene once it is made): the walls a doorway is cut
// into, for fitting and placing it.
map::RoomContour outline_only(const sgraph::Room& room) {
  auto ring = [](const std::vector<sgraph::Vec2>& corners) {
    map::Polygon::ring_type r;
    for (const sgraph::Vec2& v : corners) r.emplace_back(v.x, v.y);
    r.push_back(r.front());
    return r;
  };
  map::RoomContour c;
  c.id = room.id;
  c.polygon.outer() = ring(room.contour);
  for (const auto& h : room.holes) c.polygon.inners().push_back(ring(h));
  map::bg::correct(c.polygon);
  map::bg::envelope(c.polygon, c.box);
  c.area = std::abs(map::bg::area(c.polygon));
  c.center = map::Point(0.5 * (c.box.min_corner().x() + c.box.max_corner().x()),
                        0.5 * (c.box.min_corner().y() + c.box.max_corner().y()));
  c.convex = false;
  return c;
}

}  // namespace

ImportResult import_segmentation(const OccupancyMap& m, const Segmentation& seg,
                                 const SegmentationSettings& settings) {
  ImportResult r;
  r.kind = SourceKind::Occupancy;
  r.source = m.source;
  r.scene.source = m.source;
  const int w = m.width;
  const double cell_area = m.resolution * m.resolution;
  const double max_hole_cells = settings.min_obstacle_area / cell_area;

  std::vector<std::vector<std::vector<map::Point>>> rings(seg.rooms + 1);
  std::vector<map::Polygon> polys(seg.rooms + 1);
  {
    const std::vector<int> parted = parted_labels(seg.labels);
    std::vector<std::vector<std::uint32_t>> cells_of(seg.rooms + 1);
    for (std::size_t k = 0; k < parted.size(); ++k)
      if (parted[k] > 0) cells_of[parted[k]].push_back(static_cast<std::uint32_t>(k));
    for (int l = 1; l <= seg.rooms; ++l) {
      if (cells_of[l].empty()) continue;
      Patch patch(cells_of[l], w);
      std::vector<std::uint32_t>().swap(cells_of[l]);
      patch.mask = clean_region(patch.mask, patch.w, patch.h, max_hole_cells);
      rings[l] = patch.rings();
      if (!rings[l].empty()) polys[l] = valid_outline(rings[l], m, kTolerances[0]);
    }
  }
  // Simplification may close the gap between two neighbours: keep theirs exact. Only rooms
  // whose boxes (grown by a cell, the most an exact outline reaches past its simplified one)
  // meet can touch: an R-tree of the boxes finds them.
  {
    using Entry = std::pair<map::Box, int>;
    std::vector<Entry> boxes;
    for (int l = 1; l <= seg.rooms; ++l) {
      if (rings[l].empty()) continue;
      map::Box b = map::bg::return_envelope<map::Box>(polys[l]);
      b.min_corner() =
          map::Point(b.min_corner().x() - m.resolution, b.min_corner().y() - m.resolution);
      b.max_corner() =
          map::Point(b.max_corner().x() + m.resolution, b.max_corner().y() + m.resolution);
      boxes.emplace_back(b, l);
    }
    const map::bg::index::rtree<Entry, map::bg::index::rstar<16>> tree(boxes.begin(), boxes.end());
    std::vector<int> near;
    for (const Entry& e : boxes) {
      const int a = e.second;
      near.clear();
      tree.query(map::bg::index::intersects(e.first),
                 boost::make_function_output_iterator([&](const Entry& o) {
                   if (o.second > a) near.push_back(o.second);
                 }));
      std::sort(near.begin(), near.end());
      for (int b : near)
        if (map::bg::intersects(polys[a], polys[b])) {
          polys[a] = valid_outline(rings[a], m, 0.0);
          polys[b] = valid_outline(rings[b], m, 0.0);
        }
    }
  }

  for (const SegmentedDoorway& d : seg.doorways)
    for (int l : {d.room1, d.room2})
      if (!rings[l].empty()) square_off(polys[l], l, d, seg.labels, m);

  std::vector<sgraph::Id> id_of(seg.rooms + 1, 0);
  std::vector<map::RoomContour> contours(seg.rooms + 1);
  for (int l = 1; l <= seg.rooms; ++l) {
    if (rings[l].empty() || polys[l].outer().size() < 4) {
      r.notes.push_back("segment " + std::to_string(l) +
                        " vanished when parted from its neighbours");
      continue;
    }
    sgraph::Room room;
    room.id = static_cast<sgraph::Id>(r.scene.rooms.size()) + 1;
    room.contour = corners_of(polys[l].outer());
    for (const auto& inner : polys[l].inners()) room.holes.push_back(corners_of(inner));
    room.center_given = false;
    room.where = {m.source, 0};
    id_of[l] = room.id;
    contours[l] = outline_only(room);
    r.scene.rooms.push_back(std::move(room));
  }

  for (const SegmentedDoorway& d : seg.doorways) {
    const map::Point at = m.to_world(d.gx, d.gy);
    if (id_of[d.room1] == 0 || id_of[d.room2] == 0) continue;
    sgraph::Doorway door;
    door.id = kFirstDoorwayId + static_cast<sgraph::Id>(r.scene.doorways.size());
    door.room1_id = id_of[d.room1];
    door.room2_id = id_of[d.room2];
    door.pos = {at.x(), at.y()};
    door.where = {m.source, 0};
    const double fits = std::min(fitting_width(contours[d.room1].polygon, at),
                                 fitting_width(contours[d.room2].polygon, at));
    door.width = std::min(d.width, fits);
    const std::string between = "the opening between rooms " + std::to_string(door.room1_id) +
                                " and " + std::to_string(door.room2_id);
    if (door.width < sgraph::kMinDoorWidth) {
      r.dropped_doors.push_back({between, "the rooms' walls leave no room for it", at});
      continue;
    }
    try {
      map::build_doorway_passage(door, contours[d.room1], contours[d.room2],
                                 map::PassageSettings{});
    } catch (const sgraph::SceneError& e) {
      r.dropped_doors.push_back({between, e.reason(), at});
      continue;
    }
    if (d.width - door.width > 2 * m.resolution)
      r.notes.push_back("doorway " + std::to_string(door.id) + ": opening of " + fmt(d.width) +
                        " m narrowed to " + fmt(door.width) + " m to fit the rooms' walls");
    r.scene.doorways.push_back(door);
  }

  for (const DroppedCells& d : seg.dropped) {
    Patch patch(d.cells, w);
    separate_corners(patch.mask, patch.w, patch.h);
    DroppedRegion region;
    region.why = d.why;
    region.outline = outline(patch.rings(), m, kTolerances[0], false);
    region.area = d.cells.size() * cell_area;
    r.dropped.push_back(std::move(region));
  }

  r.notes.push_back("rooms parted up to " + fmt(seg.level) + " m from the walls: " +
                    std::to_string(seg.seeds) + " seeds, " + std::to_string(seg.merged) +
                    " joined across openings wider than " + fmt(settings.max_door_width) + " m");
  if (seg.large_rooms > 0)
    r.notes.push_back(std::to_string(seg.large_rooms) + " room(s) larger than " +
                      fmt(settings.max_room_area) + " m^2 kept: check they are not the outside");
  if (seg.specks > 0)
    r.notes.push_back(std::to_string(seg.specks) + " specks of free space (" + fmt(seg.speck_area) +
                      " m^2 in all) left out");
  return r;
}

ImportResult import_occupancy(const std::string& yaml_path, const SegmentationSettings& settings) {
  settings.validate();
  const OccupancyMap m = load_occupancy_map(yaml_path);
  return import_segmentation(m, segment_rooms(m, settings), settings);
}

std::string occupancy_import_svg(const ImportResult& result, const OccupancyMap& m,
                                 const std::map<sgraph::Id, map::Point>& label_at) {
  std::vector<unsigned char> grey(m.cells.size());
  for (int row = 0; row < m.height; ++row)
    for (int x = 0; x < m.width; ++x) {
      const int v = m.at(x, m.height - 1 - row);
      grey[static_cast<std::size_t>(row) * m.width + x] =
          v == kFree      ? 254
          : v == kUnknown ? 205
                          : static_cast<unsigned char>(std::lround(255.0 * (1.0 - v / 100.0)));
    }
  map::Box view;
  map::bg::assign_inverse(view);
  for (const auto& [gx, gy] : {std::pair{0, 0}, {m.width, 0}, {0, m.height}, {m.width, m.height}})
    map::bg::expand(view, m.to_world(gx, gy));
  ImportSvg svg(view);
  svg.add_source_image(map::png_data_uri(grey.data(), m.width, m.height, 1), m.to_world(0, 0),
                       m.width * m.resolution, m.height * m.resolution, m.origin_yaw);
  svg.add_result(result, label_at);
  return svg.str();
}

}  // namespace snav::building
