#include "snav/geometric/planning_region.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
  for (const Segment& s : map::boundary_segments(uni)) {
    const double dx = s.second.x() - s.first.x(), dy = s.second.y() - s.first.y();
    const double l2 = dx * dx + dy * dy;
    r.all_walls_.push_back({s.first.x(), s.first.y(), dx, dy, l2 > 0 ? 1.0 / l2 : 0.0});
  }
  r.finish();
  return r;
}

namespace {

// Below this many walls (pieces) a query reads them all: a room's few walls are cheaper to
// scan than grid cells. Above it, the grid; both give the same answer.
constexpr std::size_t kScanWalls = 48, kScanPieces = 8;
// Samples of a piece filling less than this share of its box are drawn by triangle.
constexpr double kMinFill = 0.1;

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

// The x-range of the convex ring's part within the band y0 <= y <= y1, or false if none.
bool band_extent(const Polygon::ring_type& ring, double y0, double y1, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
    const Point& a = ring[k];
    const Point& b = ring[k + 1];
    if (a.y() >= y0 && a.y() <= y1) {
      lo = std::min(lo, a.x());
      hi = std::max(hi, a.x());
    }
    for (double y : {y0, y1})
      if ((a.y() < y && b.y() > y) || (a.y() > y && b.y() < y)) {
        const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
  }
  return lo <= hi;
}

// The x-range of the points within r of segment a + t d, t in [0, 1], whose y lies in the
// band y0 <= y <= y1 (a superset: the clipped segment's x-range grown by r).
bool capsule_extent(double ax, double ay, double dx, double dy, double r, double y0, double y1,
                    double& lo, double& hi) {
  double t0 = 0, t1 = 1;
  const double b0 = y0 - r, b1 = y1 + r;
  if (dy == 0) {
    if (ay < b0 || ay > b1) return false;
  } else {
    double ta = (b0 - ay) / dy, tb = (b1 - ay) / dy;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  const double xa = ax + t0 * dx, xb = ax + t1 * dx;
  lo = std::min(xa, xb) - r;
  hi = std::max(xa, xb) + r;
  return true;
}

}  // namespace

int PlanningRegion::Grid::col(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - x0) / cell)), 0, cols - 1);
}

int PlanningRegion::Grid::row(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - y0) / cell)), 0, rows - 1);
}

void PlanningRegion::index() {
  grid_ = Grid();
  if (all_walls_.size() <= kScanWalls && pieces_.size() <= kScanPieces) return;
  const double w = bounds_.max_corner().x() - bounds_.min_corner().x();
  const double h = bounds_.max_corner().y() - bounds_.min_corner().y();
  // Cells about max_radius wide (a clearance query reads one), but never more than a few
  // per wall and piece, so a large region's grid stays the size of its description.
  const double limit = 4096.0 + 4.0 * double(all_walls_.size() + pieces_.size());
  double cell = std::max({0.25, std::isfinite(max_radius_) ? max_radius_ : 0.0,
                          std::sqrt(std::max(w * h, 1e-12) / limit)});
  if (!std::isfinite(max_radius_)) cell = std::max({w, h, 1e-6});
  grid_.cell = cell;
  grid_.x0 = bounds_.min_corner().x();
  grid_.y0 = bounds_.min_corner().y();
  grid_.cols = std::max(1, static_cast<int>(std::ceil(w / cell)));
  grid_.rows = std::max(1, static_cast<int>(std::ceil(h / cell)));
  const std::size_t n = static_cast<std::size_t>(grid_.cols) * grid_.rows;
  grid_.walls.assign(n, {});
  grid_.pieces.assign(n, {});
  const double eps = 1e-9;
  for (std::size_t k = 0; k < pieces_.size(); ++k) {
    const Piece& q = pieces_[k];
    for (int j = grid_.row(q.box.min_corner().y() - eps);
         j <= grid_.row(q.box.max_corner().y() + eps); ++j) {
      const double y0 = grid_.y0 + j * cell, y1 = y0 + cell;
      double lo, hi;
      if (!band_extent(q.polygon.outer(), y0 - eps, y1 + eps, lo, hi)) continue;
      for (int i = grid_.col(lo - eps); i <= grid_.col(hi + eps); ++i)
        grid_.pieces[static_cast<std::size_t>(j) * grid_.cols + i].push_back(static_cast<int>(k));
    }
  }
  // A wall goes into every cell it may lie within max_radius of; with an unbounded radius
  // the grid is one cell holding them all.
  const double reach = std::isfinite(max_radius_) ? max_radius_ + eps : cell * (w + h + 1);
  for (std::size_t k = 0; k < all_walls_.size(); ++k) {
    const Wall& s = all_walls_[k];
    for (int j = grid_.row(std::min(s.ay, s.ay + s.dy) - reach);
         j <= grid_.row(std::max(s.ay, s.ay + s.dy) + reach); ++j) {
      const double y0 = grid_.y0 + j * cell, y1 = y0 + cell;
      double lo, hi;
      if (!capsule_extent(s.ax, s.ay, s.dx, s.dy, reach, y0, y1, lo, hi)) continue;
      for (int i = grid_.col(lo); i <= grid_.col(hi); ++i)
        grid_.walls[static_cast<std::size_t>(j) * grid_.cols + i].push_back(static_cast<int>(k));
    }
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
    r.all_walls_.push_back({ring[k].x(), ring[k].y(), dx, dy, 1.0 / (dx * dx + dy * dy)});
  }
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
    const double box_area = bg::area(p.box);
    p.by_triangles = box_area > 0 && p.area < kMinFill * box_area && ring.size() >= 4;
    p.fan_area.clear();
    if (p.by_triangles) {
      double sum = 0;
      for (std::size_t k = 1; k + 2 < ring.size(); ++k) {
        sum += std::abs(orient(ring[0].x(), ring[0].y(), ring[k].x(), ring[k].y(), ring[k + 1].x(),
                               ring[k + 1].y())) /
               2;
        p.fan_area.push_back(sum);
      }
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
  index();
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
  if (grid_.cols == 0 || pieces_.size() <= kScanPieces) {
    for (std::size_t k = 0; k < pieces_.size(); ++k)
      if (inside(pieces_[k], p.x(), p.y())) return static_cast<int>(k);
    return -1;
  }
  if (p.x() < bounds_.min_corner().x() || p.x() > bounds_.max_corner().x() ||
      p.y() < bounds_.min_corner().y() || p.y() > bounds_.max_corner().y())
    return -1;
  // Every piece holding p meets p's cell, and the cell lists them in piece order.
  for (int k :
       grid_.pieces[static_cast<std::size_t>(grid_.row(p.y())) * grid_.cols + grid_.col(p.x())])
    if (inside(pieces_[k], p.x(), p.y())) return k;
  return -1;
}

bool PlanningRegion::contains(const Point& p) const { return piece_of(p) >= 0; }

double PlanningRegion::clearance(const Point& p) const {
  const int k = piece_of(p);
  if (k < 0) return -1.0;
  double d2 = max_radius_ * max_radius_;
  auto near = [&](const Wall& w) {
    d2 = std::min(d2, point_segment2(p.x(), p.y(), w.ax, w.ay, w.dx, w.dy, w.inv_len2));
  };
  if (grid_.cols == 0) {
    for (const Wall& w : all_walls_) near(w);
  } else {
    for (int w :
         grid_.walls[static_cast<std::size_t>(grid_.row(p.y())) * grid_.cols + grid_.col(p.x())])
      near(all_walls_[w]);
  }
  return std::sqrt(d2);
}

bool PlanningRegion::segment_clear(const Point& a, const Point& b, double r, double step) const {
  const double ax = a.x(), ay = a.y(), dx = b.x() - ax, dy = b.y() - ay;
  const double l2 = dx * dx + dy * dy, inv = l2 > 0 ? 1.0 / l2 : 0.0;
  const double lx = std::min(ax, b.x()) - r, hx = std::max(ax, b.x()) + r;
  const double ly = std::min(ay, b.y()) - r, hy = std::max(ay, b.y()) + r;
  const double r2 = r * r;
  // Whether wall w keeps r from the segment.
  auto clear_of = [&](const Wall& w) {
    const double wx1 = w.ax + w.dx, wy1 = w.ay + w.dy;
    if (std::max(w.ax, wx1) < lx || std::min(w.ax, wx1) > hx || std::max(w.ay, wy1) < ly ||
        std::min(w.ay, wy1) > hy)
      return true;
    // Two segments are at least r apart when they do not cross and each end point of one is
    // at least r from the other.
    const double o1 = orient(ax, ay, b.x(), b.y(), w.ax, w.ay),
                 o2 = orient(ax, ay, b.x(), b.y(), wx1, wy1);
    const double o3 = orient(w.ax, w.ay, wx1, wy1, ax, ay),
                 o4 = orient(w.ax, w.ay, wx1, wy1, b.x(), b.y());
    if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0))) return false;
    return !(point_segment2(w.ax, w.ay, ax, ay, dx, dy, inv) < r2 ||
             point_segment2(wx1, wy1, ax, ay, dx, dy, inv) < r2 ||
             point_segment2(ax, ay, w.ax, w.ay, w.dx, w.dy, w.inv_len2) < r2 ||
             point_segment2(b.x(), b.y(), w.ax, w.ay, w.dx, w.dy, w.inv_len2) < r2);
  };
  if (grid_.cols == 0 || all_walls_.size() <= kScanWalls) {
    for (const Wall& w : all_walls_)
      if (!clear_of(w)) return false;
  } else {
    // A wall within r of the segment has a point in a cell within r of it, and every cell a
    // wall touches lists it: read those cells, each wall once.
    thread_local std::vector<std::uint32_t> seen;
    thread_local std::uint32_t stamp = 0;
    if (seen.size() < all_walls_.size()) seen.resize(all_walls_.size(), 0);
    if (++stamp == 0) {
      std::fill(seen.begin(), seen.end(), 0);
      stamp = 1;
    }
    for (int j = grid_.row(ly); j <= grid_.row(hy); ++j) {
      const double y0 = grid_.y0 + j * grid_.cell, y1 = y0 + grid_.cell;
      double lo, hi;
      if (!capsule_extent(ax, ay, dx, dy, r, y0, y1, lo, hi)) continue;
      for (int i = grid_.col(lo); i <= grid_.col(hi); ++i)
        for (int w : grid_.walls[static_cast<std::size_t>(j) * grid_.cols + i]) {
          if (seen[w] == stamp) continue;
          seen[w] = stamp;
          if (!clear_of(all_walls_[w])) return false;
        }
    }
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
    if (q.by_triangles) {
      const auto& ring = q.polygon.outer();
      const double v = rng.uniformReal(0.0, q.fan_area.back());
      const std::size_t t = std::min<std::size_t>(
          std::upper_bound(q.fan_area.begin(), q.fan_area.end(), v) - q.fan_area.begin(),
          q.fan_area.size() - 1);
      double s = rng.uniformReal(0.0, 1.0), u = rng.uniformReal(0.0, 1.0);
      if (s + u > 1) {
        s = 1 - s;
        u = 1 - u;
      }
      const Point &o = ring[0], &e1 = ring[t + 1], &e2 = ring[t + 2];
      const Point p(o.x() + s * (e1.x() - o.x()) + u * (e2.x() - o.x()),
                    o.y() + s * (e1.y() - o.y()) + u * (e2.y() - o.y()));
      if (piece_of(p) == static_cast<int>(k)) return p;
      continue;
    }
    // Rejection within the piece drawn: drawing a new piece after each miss would favour
    // the pieces that fill their boxes (a triangle half as often as a rectangle of its area).
    // Draws in sequence, y first: the order GCC gave the arguments before, so that every
    // compiler draws the same points from a seed (argument order is unspecified).
    Point p;
    do {
      const double y = rng.uniformReal(q.box.min_corner().y(), q.box.max_corner().y());
      const double x = rng.uniformReal(q.box.min_corner().x(), q.box.max_corner().x());
      p = Point(x, y);
    } while (!inside(q, p.x(), p.y()));
    if (piece_of(p) == static_cast<int>(k)) return p;
  }
}

}  // namespace snav::geometric
