#include "semantic/room_geodesic.h"

#include <cmath>
#include <limits>
#include <queue>

#include <boost/geometry/geometries/linestring.hpp>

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
  add_reflex(polygon_.outer(), corners_);
  for (const auto& inner : polygon_.inners()) add_reflex(inner, corners_);
  const std::size_t n = corners_.size();
  edges_.assign(n, std::vector<double>(n, kInf));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (visible(corners_[i], corners_[j])) edges_[i][j] = edges_[j][i] = dist(corners_[i], corners_[j]);
}

bool RoomGeodesic::visible(const map::Point& a, const map::Point& b) const {
  const bg::model::linestring<map::Point> seg{a, b};
  return bg::covered_by(seg, polygon_);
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
