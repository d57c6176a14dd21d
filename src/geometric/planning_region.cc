#include "geometric/planning_region.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace snav::geometric {

namespace bg = boost::geometry;
using map::Box;
using map::Point;
using map::Polygon;
using map::Segment;

namespace {
std::vector<Segment> boundary_segments(const map::MultiPolygon& mp) {
  std::vector<Segment> out;
  auto add = [&](const Polygon::ring_type& ring) {
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) out.emplace_back(ring[k], ring[k + 1]);
  };
  for (const Polygon& p : mp) {
    add(p.outer());
    for (const auto& in : p.inners()) add(in);
  }
  return out;
}
}  // namespace

PlanningRegion PlanningRegion::from_map(const map::GlobalMap& m, const std::vector<sgraph::Id>& rooms,
                                        const std::vector<sgraph::Id>& doorways, double max_radius,
                                        const std::set<sgraph::Id>& blocked) {
  PlanningRegion r;
  r.max_radius_ = max_radius;
  for (sgraph::Id id : rooms) {
    const map::RoomContour* c = m.room(id);
    if (!c) throw std::invalid_argument("planning region: no room " + std::to_string(id));
    r.pieces_.push_back({c->polygon, c->box, c->area, {}});
  }
  for (sgraph::Id id : doorways) {
    const map::DoorwayPassage* d = m.doorway(id);
    if (!d) throw std::invalid_argument("planning region: no doorway " + std::to_string(id));
    if (!d->open) continue;
    Piece p{d->polygon, {}, std::abs(bg::area(d->polygon)), {}};
    bg::envelope(p.polygon, p.box);
    r.pieces_.push_back(p);
  }
  // The free space around the region: its rooms, their open unblocked doorways and the
  // rooms beyond them.
  std::set<sgraph::Id> around_rooms(rooms.begin(), rooms.end());
  std::vector<const Polygon*> around;
  for (const map::DoorwayPassage& d : m.doorways()) {
    if (!d.open || blocked.count(d.id)) continue;
    const bool touches = around_rooms.count(d.room1_id) || around_rooms.count(d.room2_id);
    if (!touches) continue;
    around.push_back(&d.polygon);
  }
  std::set<sgraph::Id> beyond = around_rooms;
  for (const map::DoorwayPassage& d : m.doorways())
    if (d.open && !blocked.count(d.id) && (around_rooms.count(d.room1_id) || around_rooms.count(d.room2_id))) {
      beyond.insert(d.room1_id);
      beyond.insert(d.room2_id);
    }
  for (sgraph::Id id : beyond) around.push_back(&m.room(id)->polygon);
  map::MultiPolygon uni;
  for (const Polygon* p : around) {
    map::MultiPolygon next;
    bg::union_(uni, *p, next);
    uni = std::move(next);
  }
  const std::vector<Segment> walls = boundary_segments(uni);
  for (Piece& p : r.pieces_) {
    const Box near(Point(p.box.min_corner().x() - max_radius, p.box.min_corner().y() - max_radius),
                   Point(p.box.max_corner().x() + max_radius, p.box.max_corner().y() + max_radius));
    for (const Segment& s : walls) {
      Box sb;
      bg::envelope(s, sb);
      if (bg::intersects(sb, near)) p.walls.push_back(s);
    }
  }
  r.finish();
  return r;
}

PlanningRegion PlanningRegion::from_box(const Box& box) {
  PlanningRegion r;
  Piece p;
  bg::convert(box, p.polygon);
  bg::correct(p.polygon);
  p.box = box;
  p.area = bg::area(box);
  const auto& ring = p.polygon.outer();
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) p.walls.emplace_back(ring[k], ring[k + 1]);
  r.max_radius_ = std::numeric_limits<double>::infinity();
  r.pieces_.push_back(p);
  r.finish();
  return r;
}

void PlanningRegion::finish() {
  total_area_ = 0;
  cumulative_area_.clear();
  bounds_ = pieces_.empty() ? Box() : pieces_.front().box;
  for (const Piece& p : pieces_) {
    total_area_ += p.area;
    cumulative_area_.push_back(total_area_);
    bg::expand(bounds_, p.box);
  }
}

int PlanningRegion::piece_of(const Point& p) const {
  for (std::size_t k = 0; k < pieces_.size(); ++k) {
    const Piece& q = pieces_[k];
    if (p.x() < q.box.min_corner().x() || p.x() > q.box.max_corner().x() || p.y() < q.box.min_corner().y() ||
        p.y() > q.box.max_corner().y())
      continue;
    if (bg::covered_by(p, q.polygon)) return static_cast<int>(k);
  }
  return -1;
}

bool PlanningRegion::contains(const Point& p) const { return piece_of(p) >= 0; }

double PlanningRegion::clearance(const Point& p) const {
  const int k = piece_of(p);
  if (k < 0) return -1.0;
  double d = max_radius_;
  for (const Segment& s : pieces_[k].walls) d = std::min(d, static_cast<double>(bg::distance(p, s)));
  return d;
}

Point PlanningRegion::sample(ompl::RNG& rng) const {
  if (pieces_.empty()) throw std::logic_error("sampling an empty planning region");
  // Area-weighted piece, then uniform in it by rejection from its box. Pieces overlap a
  // little (a passage reaches into its rooms): a point is kept only by the first piece
  // that holds it, so overlaps are not sampled twice as often.
  for (;;) {
    const double u = rng.uniformReal(0.0, total_area_);
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), u) - cumulative_area_.begin(),
        pieces_.size() - 1);
    const Piece& q = pieces_[k];
    const Point p(rng.uniformReal(q.box.min_corner().x(), q.box.max_corner().x()),
                  rng.uniformReal(q.box.min_corner().y(), q.box.max_corner().y()));
    if (bg::covered_by(p, q.polygon) && piece_of(p) == static_cast<int>(k)) return p;
  }
}

}  // namespace snav::geometric
