#include "semantic/room_geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>


namespace snav::semantic {
namespace {

namespace bg = boost::geometry;
constexpr double kInf = std::numeric_limits<double>::infinity();

double dist(const map::Point& a, const map::Point& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Corners where the room's inside spans more than half a turn. Boost.Geometry's rings (outer
// clockwise, holes counter-clockwise) keep the inside on the right, so there a ring turns left.
template <typename Ring>
void add_reflex(const Ring& ring, std::vector<map::Point>& out) {
  const std::size_t n = ring.size() - 1;  // closed: the last point repeats the first
  for (std::size_t k = 0; k < n; ++k) {
    const map::Point& a = ring[(k + n - 1) % n];
    const map::Point& b = ring[k];
    const map::Point& c = ring[(k + 1) % n];
    const double cross =
        (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
    if (cross > 1e-12) out.push_back(b);
  }
}

}  // namespace

RoomGeodesic::RoomGeodesic(const map::RoomContour& room) : polygon_(room.polygon) {
  std::vector<map::Segment> edges;
  auto add_edges = [&](const auto& ring) {
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) edges.emplace_back(ring[k], ring[k + 1]);
  };
  add_edges(polygon_.outer());
  for (const auto& inner : polygon_.inners()) add_edges(inner);
  walls_ = EdgeTree(edges.begin(), edges.end());
  add_reflex(polygon_.outer(), corners_);
  for (const auto& inner : polygon_.inners()) add_reflex(inner, corners_);
  const std::size_t n = corners_.size();
  edges_.assign(n, std::vector<double>(n, kInf));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (visible(corners_[i], corners_[j])) edges_[i][j] = edges_[j][i] = dist(corners_[i], corners_[j]);
}

bool RoomGeodesic::visible(const map::Point& a, const map::Point& b) const {
  // Inside the room (boundary included) when no wall crosses the segment and each piece of
  // it between the ring corners it touches is inside: the piece's midpoint tells. Walls
  // near the segment come from the R-tree, so a test reads a few edges, not the outline.
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double len2 = dx * dx + dy * dy;
  auto orient = [](const map::Point& p, const map::Point& q, const map::Point& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double eps = 1e-9 * std::max(1.0, len2);
  std::vector<double> cuts = {0.0, 1.0};
  namespace bgi = boost::geometry::index;
  for (auto it = walls_.qbegin(bgi::intersects(map::Segment(a, b))); it != walls_.qend(); ++it) {
    const map::Point &p = it->first, &q = it->second;
    const double o1 = orient(a, b, p), o2 = orient(a, b, q);
    const double o3 = orient(p, q, a), o4 = orient(p, q, b);
    if (((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) &&
        ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps)))
      return false;  // a wall crosses it
    for (const map::Point* v : {&p, &q})
      if (len2 > 0 && std::abs(orient(a, b, *v)) <= eps) {
        const double t = ((v->x() - a.x()) * dx + (v->y() - a.y()) * dy) / len2;
        if (t > 0 && t < 1) cuts.push_back(t);
      }
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    if (cuts[k + 1] - cuts[k] < 1e-12) continue;
    const double t = 0.5 * (cuts[k] + cuts[k + 1]);
    if (!bg::covered_by(map::Point(a.x() + t * dx, a.y() + t * dy), polygon_)) return false;
  }
  return true;
}

map::Point RoomGeodesic::into_room(const map::Point& p, double& step) const {
  step = 0;
  if (bg::covered_by(p, polygon_)) return p;
  map::Point best = p;
  double d = kInf;
  auto ring_closest = [&](const auto& ring) {
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
      const map::Point q = map::closest_on_segment(p, ring[k], ring[k + 1]);
      if (const double e = dist(p, q); e < d) d = e, best = q;
    }
  };
  ring_closest(polygon_.outer());
  for (const auto& inner : polygon_.inners()) ring_closest(inner);
  step = d;
  return best;
}

double RoomGeodesic::distance(const map::Point& a0, const map::Point& b0) const {
  double sa = 0, sb = 0;
  const map::Point a = into_room(a0, sa), b = into_room(b0, sb);
  if (visible(a, b)) return sa + dist(a, b) + sb;
  // Dijkstra over the corners, from those a sees to those b sees.
  const std::size_t n = corners_.size();
  std::vector<double> d(n, kInf);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (std::size_t i = 0; i < n; ++i)
    if (visible(a, corners_[i])) open.emplace(d[i] = dist(a, corners_[i]), i);
  std::vector<char> done(n, 0);
  while (!open.empty()) {
    const std::size_t i = open.top().second;
    open.pop();
    if (done[i]) continue;
    done[i] = 1;
    for (std::size_t j = 0; j < n; ++j)
      if (!done[j] && d[i] + edges_[i][j] < d[j]) open.emplace(d[j] = d[i] + edges_[i][j], j);
  }
  double best = kInf;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(d[i]) && visible(corners_[i], b)) best = std::min(best, d[i] + dist(corners_[i], b));
  // Two points of one connected room always join; infinity would mean a broken contour.
  return sa + (std::isfinite(best) ? best : dist(a, b)) + sb;
}

}  // namespace snav::semantic
