#include "snav/geometric/planning_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "snav/geometric/navigation_mesh.h"

namespace snav::geometric {

namespace bg = boost::geometry;
using map::Box;
using map::Point;
using map::Polygon;
using map::Segment;

PlanningRegion PlanningRegion::from_map(const map::GlobalMap& m,
                                        const std::vector<sgraph::Id>& rooms,
                                        const std::vector<sgraph::Id>& doorways, double max_radius,
                                        const std::set<sgraph::Id>& blocked) {
  PlanningRegion r;
  r.max_radius_ = max_radius;
  for (sgraph::Id id : rooms) {
    const map::RoomContour* c = m.room(id);
    if (!c) throw std::invalid_argument("planning region: no room " + std::to_string(id));
    if (c->convex) {
      Piece p;
      p.polygon = c->polygon;
      p.box = c->box;
      p.area = c->area;
      r.pieces_.push_back(std::move(p));
      continue;
    }
    // An L-shaped or holed room: its convex cells, so that `inside` stays a test of
    // half-planes (cells share edges only, so sampling stays uniform).
    const NavigationMesh mesh(map::MultiPolygon{c->polygon});
    for (const NavigationMesh::Cell& cell : mesh.cells()) {
      Piece p;
      for (int v : cell.v) p.polygon.outer().push_back(mesh.vertices()[v]);
      p.polygon.outer().push_back(p.polygon.outer().front());
      bg::correct(p.polygon);
      p.area = std::abs(bg::area(p.polygon));
      bg::envelope(p.polygon, p.box);
      r.pieces_.push_back(std::move(p));
    }
  }
  for (sgraph::Id id : doorways) {
    const map::DoorwayPassage* d = m.doorway(id);
    if (!d) throw std::invalid_argument("planning region: no doorway " + std::to_string(id));
    if (!d->open) continue;
    Piece p;
    p.polygon = d->polygon;
    p.area = std::abs(bg::area(d->polygon));
    bg::envelope(p.polygon, p.box);
    r.pieces_.push_back(p);
  }
  // The free space around the region: its rooms, their open unblocked doorways and the
  // rooms beyond them.
  std::set<sgraph::Id> beyond(rooms.begin(), rooms.end()), passages;
  for (sgraph::Id id : rooms)
    for (const map::DoorwayPassage* d : m.doorways_of(id))
      if (d->open && !blocked.count(d->id)) {
        passages.insert(d->id);
        beyond.insert(d->room1_id);
        beyond.insert(d->room2_id);
      }
  std::vector<const Polygon*> around;
  for (sgraph::Id id : passages) around.push_back(&m.doorway(id)->polygon);
  for (sgraph::Id id : beyond) around.push_back(&m.room(id)->polygon);
  const map::MultiPolygon uni = map::union_of(around);
  const std::vector<Segment> walls = map::boundary_segments(uni);
  for (const Segment& s : walls) {
    const double dx = s.second.x() - s.first.x(), dy = s.second.y() - s.first.y();
    const double l2 = dx * dx + dy * dy;
    r.all_walls_.push_back({s.first.x(), s.first.y(), dx, dy, l2 > 0 ? 1.0 / l2 : 0.0});
  }
  for (Piece& p : r.pieces_) {
    const Box near(Point(p.box.min_corner().x() - max_radius, p.box.min_corner().y() - max_radius),
                   Point(p.box.max_corner().x() + max_radius, p.box.max_corner().y() + max_radius));
    for (const Segment& s : walls) {
      Box sb;
      bg::envelope(s, sb);
      if (!bg::intersects(sb, near)) continue;
      const double dx = s.second.x() - s.first.x(), dy = s.second.y() - s.first.y();
      const double l2 = dx * dx + dy * dy;
      p.walls.push_back({s.first.x(), s.first.y(), dx, dy, l2 > 0 ? 1.0 / l2 : 0.0});
    }
  }
  for (Piece& p : r.pieces_) index_walls(p, max_radius);
  r.finish();
  return r;
}

void PlanningRegion::index_walls(Piece& q, double max_radius) {
  q.cell = std::max(0.25, max_radius);
  const double x0 = q.box.min_corner().x(), y0 = q.box.min_corner().y();
  q.cols = std::max(1, static_cast<int>(std::ceil((q.box.max_corner().x() - x0) / q.cell)));
  q.rows = std::max(1, static_cast<int>(std::ceil((q.box.max_corner().y() - y0) / q.cell)));
  q.cells.assign(static_cast<std::size_t>(q.cols) * q.rows, {});
  for (std::size_t w = 0; w < q.walls.size(); ++w) {
    const Wall& s = q.walls[w];
    // The wall's box grown by max_radius covers every cell it can be that close to.
    const double lx = std::min(s.ax, s.ax + s.dx) - max_radius,
                 hx = std::max(s.ax, s.ax + s.dx) + max_radius;
    const double ly = std::min(s.ay, s.ay + s.dy) - max_radius,
                 hy = std::max(s.ay, s.ay + s.dy) + max_radius;
    const int i0 = std::max(0, static_cast<int>(std::floor((lx - x0) / q.cell)));
    const int i1 = std::min(q.cols - 1, static_cast<int>(std::floor((hx - x0) / q.cell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((ly - y0) / q.cell)));
    const int j1 = std::min(q.rows - 1, static_cast<int>(std::floor((hy - y0) / q.cell)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        q.cells[static_cast<std::size_t>(j) * q.cols + i].push_back(static_cast<int>(w));
  }
}

PlanningRegion PlanningRegion::from_box(const Box& box) {
  PlanningRegion r;
  Piece p;
  bg::convert(box, p.polygon);
  bg::correct(p.polygon);
  p.box = box;
  p.area = bg::area(box);
  const auto& ring = p.polygon.outer();
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
    const double dx = ring[k + 1].x() - ring[k].x(), dy = ring[k + 1].y() - ring[k].y();
    p.walls.push_back({ring[k].x(), ring[k].y(), dx, dy, 1.0 / (dx * dx + dy * dy)});
  }
  r.all_walls_ = p.walls;
  r.max_radius_ = std::numeric_limits<double>::infinity();
  r.pieces_.push_back(p);
  r.finish();
  return r;
}

void PlanningRegion::finish() {
  // Pieces are convex (room contours, passages, a box): inside = on the inner side of every
  // edge. Boost rings are clockwise, so the inside is on the right of each edge.
  for (Piece& p : pieces_) {
    p.edges.clear();
    const auto& ring = p.polygon.outer();
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
      const double dx = ring[k + 1].x() - ring[k].x(), dy = ring[k + 1].y() - ring[k].y();
      const double len = std::hypot(dx, dy);
      if (len < 1e-12) continue;
      const double nx = dy / len, ny = -dx / len;  // right-hand normal
      p.edges.push_back({nx, ny, -(nx * ring[k].x() + ny * ring[k].y())});
    }
  }
  total_area_ = 0;
  cumulative_area_.clear();
  bounds_ = pieces_.empty() ? Box() : pieces_.front().box;
  for (const Piece& p : pieces_) {
    total_area_ += p.area;
    cumulative_area_.push_back(total_area_);
    bg::expand(bounds_, p.box);
  }
}

bool PlanningRegion::inside(const Piece& q, double x, double y) {
  if (x < q.box.min_corner().x() || x > q.box.max_corner().x() || y < q.box.min_corner().y() ||
      y > q.box.max_corner().y())
    return false;
  for (const Edge& e : q.edges)
    if (e.nx * x + e.ny * y + e.c < -1e-12) return false;
  return true;
}

int PlanningRegion::piece_of(const Point& p) const {
  for (std::size_t k = 0; k < pieces_.size(); ++k)
    if (inside(pieces_[k], p.x(), p.y())) return static_cast<int>(k);
  return -1;
}

bool PlanningRegion::contains(const Point& p) const { return piece_of(p) >= 0; }

double PlanningRegion::clearance(const Point& p) const {
  const int k = piece_of(p);
  if (k < 0) return -1.0;
  const Piece& q = pieces_[k];
  double d2 = max_radius_ * max_radius_;
  auto near = [&](const Wall& w) {
    const double px = p.x() - w.ax, py = p.y() - w.ay;
    const double t = std::clamp((px * w.dx + py * w.dy) * w.inv_len2, 0.0, 1.0);
    const double ex = px - t * w.dx, ey = py - t * w.dy;
    d2 = std::min(d2, ex * ex + ey * ey);
  };
  if (q.cells.empty()) {
    for (const Wall& w : q.walls) near(w);
  } else {
    const int i =
        std::clamp(static_cast<int>((p.x() - q.box.min_corner().x()) / q.cell), 0, q.cols - 1);
    const int j =
        std::clamp(static_cast<int>((p.y() - q.box.min_corner().y()) / q.cell), 0, q.rows - 1);
    for (int w : q.cells[static_cast<std::size_t>(j) * q.cols + i]) near(q.walls[w]);
  }
  return std::sqrt(d2);
}

namespace {

// Squared distance from (px, py) to the segment a + t d, t in [0, 1].
inline double point_segment2(double px, double py, double ax, double ay, double dx, double dy,
                             double inv_l2) {
  const double qx = px - ax, qy = py - ay;
  const double t = std::clamp((qx * dx + qy * dy) * inv_l2, 0.0, 1.0);
  const double ex = qx - t * dx, ey = qy - t * dy;
  return ex * ex + ey * ey;
}

inline double orient(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

}  // namespace

bool PlanningRegion::segment_clear(const Point& a, const Point& b, double r, double step) const {
  const double ax = a.x(), ay = a.y(), dx = b.x() - ax, dy = b.y() - ay;
  const double l2 = dx * dx + dy * dy, inv = l2 > 0 ? 1.0 / l2 : 0.0;
  const double lx = std::min(ax, b.x()) - r, hx = std::max(ax, b.x()) + r;
  const double ly = std::min(ay, b.y()) - r, hy = std::max(ay, b.y()) + r;
  const double r2 = r * r;
  for (const Wall& w : all_walls_) {
    const double wx1 = w.ax + w.dx, wy1 = w.ay + w.dy;
    if (std::max(w.ax, wx1) < lx || std::min(w.ax, wx1) > hx || std::max(w.ay, wy1) < ly ||
        std::min(w.ay, wy1) > hy)
      continue;
    // Two segments are at least r apart when they do not cross and each end point of one is
    // at least r from the other.
    const double o1 = orient(ax, ay, b.x(), b.y(), w.ax, w.ay),
                 o2 = orient(ax, ay, b.x(), b.y(), wx1, wy1);
    const double o3 = orient(w.ax, w.ay, wx1, wy1, ax, ay),
                 o4 = orient(w.ax, w.ay, wx1, wy1, b.x(), b.y());
    if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0))) return false;
    if (point_segment2(w.ax, w.ay, ax, ay, dx, dy, inv) < r2 ||
        point_segment2(wx1, wy1, ax, ay, dx, dy, inv) < r2 ||
        point_segment2(ax, ay, w.ax, w.ay, w.dx, w.dy, w.inv_len2) < r2 ||
        point_segment2(b.x(), b.y(), w.ax, w.ay, w.dx, w.dy, w.inv_len2) < r2)
      return false;
  }
  // Clear of the walls; the centre must also stay in the region (not stray through a
  // doorway that is not on the route).
  const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(l2) / step)));
  for (int k = 0; k <= n; ++k) {
    const double t = double(k) / n;
    if (piece_of(Point(ax + t * dx, ay + t * dy)) < 0) return false;
  }
  return true;
}

Point PlanningRegion::sample(ompl::RNG& rng) const {
  if (pieces_.empty()) throw std::logic_error("sampling an empty planning region");
  // Area-weighted piece, then uniform in it by rejection from its box. Pieces overlap a
  // little (a passage reaches into its rooms): a point is kept only by the first piece
  // that holds it, so overlaps are not sampled twice as often.
  for (;;) {
    const double u = rng.uniformReal(0.0, total_area_);
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), u) -
            cumulative_area_.begin(),
        pieces_.size() - 1);
    const Piece& q = pieces_[k];
    // Draws in sequence, y first: the order GCC gave the arguments before, so that every
    // compiler draws the same points from a seed (argument order is unspecified).
    const double y = rng.uniformReal(q.box.min_corner().y(), q.box.max_corner().y());
    const double x = rng.uniformReal(q.box.min_corner().x(), q.box.max_corner().x());
    const Point p(x, y);
    if (inside(q, p.x(), p.y()) && piece_of(p) == static_cast<int>(k)) return p;
  }
}

}  // namespace snav::geometric
