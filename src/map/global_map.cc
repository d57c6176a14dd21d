#include "snav/map/global_map.h"

#include <algorithm>
#include <iterator>
#include <limits>
#include <unordered_map>

#include "snav/sgraph/scene_error.h"

namespace snav::map {
namespace bgi = boost::geometry::index;
using sgraph::SceneError;

namespace {

void check_overlaps(const sgraph::Scene& scene, const std::vector<RoomContour>& rooms,
                    double tolerance) {
  using Entry = std::pair<Box, std::size_t>;
  std::vector<Entry> boxes;
  for (std::size_t k = 0; k < rooms.size(); ++k) boxes.emplace_back(rooms[k].box, k);
  const bgi::rtree<Entry, bgi::quadratic<16>> index(boxes.begin(), boxes.end());
  for (std::size_t b = 0; b < rooms.size(); ++b) {
    // Each pair once, the later room named (as the file lists them), in the file's order.
    std::vector<std::size_t> earlier;
    for (auto it = index.qbegin(bgi::intersects(rooms[b].box)); it != index.qend(); ++it)
      if (it->second < b) earlier.push_back(it->second);
    std::sort(earlier.begin(), earlier.end());
    for (std::size_t a : earlier) {
      std::vector<Polygon> common;
      bg::intersection(rooms[a].polygon, rooms[b].polygon, common);
      double width = 0;
      for (const Polygon& p : common) width = std::max(width, overlap_depth(p));
      if (width > tolerance)
        throw SceneError(
            scene.rooms[b].where, "room " + std::to_string(rooms[b].id),
            "overlaps room " + std::to_string(rooms[a].id) + " by " + std::to_string(width) +
                " m (more than the " + std::to_string(tolerance) + " m tolerance)",
            "check both rooms' planes or outlines: neighbouring rooms meet at a wall, they do not overlap");
    }
  }
}

}  // namespace

GlobalMap GlobalMap::build(const sgraph::Scene& scene, const MapSettings& settings) {
  settings.validate();
  GlobalMap m;
  m.settings_ = settings;
  for (const sgraph::Room& r : scene.rooms) m.rooms_.push_back(build_room_contour(r));
  check_overlaps(scene, m.rooms_, settings.overlap_tolerance);

  for (std::size_t k = 0; k < m.rooms_.size(); ++k) m.room_by_id_[m.rooms_[k].id] = k;
  for (const sgraph::Doorway& d : scene.doorways)
    m.doorways_.push_back(build_doorway_passage(d, m.rooms_[m.room_by_id_.at(d.room1_id)],
                                                m.rooms_[m.room_by_id_.at(d.room2_id)],
                                                settings.passage));
  for (std::size_t k = 0; k < m.doorways_.size(); ++k) {
    const DoorwayPassage& d = m.doorways_[k];
    m.door_by_id_[d.id] = k;
    m.doors_of_room_[d.room1_id].push_back(k);
    m.doors_of_room_[d.room2_id].push_back(k);
  }

  m.free_ = m.free_space_excluding({}, {});
  m.free_area_ = bg::area(m.free_);
  bg::envelope(m.free_, m.bounds_);

  Box grid = m.bounds_;
  grid.min_corner() = Point(grid.min_corner().x() - settings.sdf_margin,
                            grid.min_corner().y() - settings.sdf_margin);
  grid.max_corner() = Point(grid.max_corner().x() + settings.sdf_margin,
                            grid.max_corner().y() + settings.sdf_margin);
  m.sdf_ = SignedDistanceField::build(m.free_, grid, settings.sdf_resolution);

  const std::vector<Segment> segs = boundary_segments(m.free_);
  m.walls_ = SegmentTree(segs.begin(), segs.end());
  std::vector<BoxEntry> rb, db;
  for (std::size_t k = 0; k < m.rooms_.size(); ++k) rb.emplace_back(m.rooms_[k].box, k);
  for (std::size_t k = 0; k < m.doorways_.size(); ++k) {
    Box b;
    bg::envelope(m.doorways_[k].polygon, b);
    db.emplace_back(b, k);
  }
  m.room_index_ = BoxTree(rb.begin(), rb.end());
  m.door_index_ = BoxTree(db.begin(), db.end());
  return m;
}

MultiPolygon GlobalMap::free_space_excluding(const std::set<sgraph::Id>& doorways,
                                             const std::set<sgraph::Id>& rooms) const {
  std::vector<const Polygon*> parts;
  for (const RoomContour& r : rooms_)
    if (!rooms.count(r.id)) parts.push_back(&r.polygon);
  for (const DoorwayPassage& p : doorways_)
    if (p.open && !doorways.count(p.id) && !rooms.count(p.room1_id) && !rooms.count(p.room2_id))
      parts.push_back(&p.polygon);
  return union_of(parts);
}

const RoomContour* GlobalMap::room(sgraph::Id id) const {
  const auto it = room_by_id_.find(id);
  return it == room_by_id_.end() ? nullptr : &rooms_[it->second];
}

const DoorwayPassage* GlobalMap::doorway(sgraph::Id id) const {
  const auto it = door_by_id_.find(id);
  return it == door_by_id_.end() ? nullptr : &doorways_[it->second];
}

std::vector<const DoorwayPassage*> GlobalMap::doorways_of(sgraph::Id room) const {
  std::vector<const DoorwayPassage*> out;
  if (const auto it = doors_of_room_.find(room); it != doors_of_room_.end())
    for (std::size_t k : it->second) out.push_back(&doorways_[k]);
  return out;
}

namespace {
// Lowest id among the items whose polygon covers `p` and that pass `keep`; the index
// narrows the candidates to those whose box covers `p`.
template <typename Tree, typename Items, typename Keep>
std::optional<sgraph::Id> lowest_covering(const Tree& index, const Items& items, const Point& p,
                                          Keep keep) {
  std::optional<sgraph::Id> best;
  for (auto it = index.qbegin(bgi::covers(p)); it != index.qend(); ++it) {
    const auto& item = items[it->second];
    if (keep(item) && bg::covered_by(p, item.polygon) && (!best || item.id < *best)) best = item.id;
  }
  return best;
}
}  // namespace

std::optional<sgraph::Id> GlobalMap::room_at(const Point& p) const {
  return lowest_covering(room_index_, rooms_, p, [](const RoomContour&) { return true; });
}

std::optional<sgraph::Id> GlobalMap::doorway_at(const Point& p) const {
  return lowest_covering(door_index_, doorways_, p, [](const DoorwayPassage&) { return true; });
}

bool GlobalMap::is_free(const Point& p) const {
  return room_at(p) ||
         lowest_covering(door_index_, doorways_, p, [](const DoorwayPassage& d) { return d.open; });
}

double GlobalMap::wall_distance(const Point& p) const {
  if (walls_.empty()) return -std::numeric_limits<double>::infinity();
  // The rtree's nearest gives an upper bound; every segment closer than it has its box
  // inside the square of that half-size, so one box query makes the answer exact.
  double d = std::numeric_limits<double>::infinity();
  for (auto it = walls_.qbegin(bgi::nearest(p, 1)); it != walls_.qend(); ++it)
    d = bg::distance(p, *it);
  const Box around(Point(p.x() - d, p.y() - d), Point(p.x() + d, p.y() + d));
  for (auto it = walls_.qbegin(bgi::intersects(around)); it != walls_.qend(); ++it)
    d = std::min(d, static_cast<double>(bg::distance(p, *it)));
  return is_free(p) ? d : -d;
}

bool GlobalMap::disc_fits(const Point& p, double r) const { return wall_distance(p) >= r; }

}  // namespace snav::map
