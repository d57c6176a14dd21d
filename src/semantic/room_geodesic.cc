#include "semantic/room_geodesic.h"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "snav/geometric/polyanya.h"

namespace snav::semantic {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using map::Point;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The length every answer is summed from, in the order the path runs: both methods give
// the same bits for the same path.
double dist(const Point& a, const Point& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

// One tolerance: points closer than kTol are one point, and a point that close to a line
// lies on it. Metres: far below a map's precision, far above
// double rounding on building-sized coordinates.
constexpr double kTol = 1e-9;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// +1 when p lies left of a -> b, -1 right, 0 within kTol of the line (or a and b one point).
int side(const Point& a, const Point& b, const Point& p) {
  const double c = cross(a, b, p);
  const double dx = b.x() - a.x(), dy = b.y() - a.y(), l2 = dx * dx + dy * dy;
  if (l2 == 0 || c * c <= kTol * kTol * l2) return 0;
  return c > 0 ? 1 : -1;
}

// Corners where the room's inside spans more than half a turn. Boost.Geometry's rings (outer
// clockwise, holes counter-clockwise) keep the inside on the right, so there a ring turns left.
template <typename Ring>
void add_reflex(const Ring& ring, std::vector<Point>& out) {
  const std::size_t n = ring.size() - 1;  // closed: the last point repeats the first
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = ring[(k + n - 1) % n];
    const Point& b = ring[k];
    const Point& c = ring[(k + 1) % n];
    const double cross = (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
    if (cross > 1e-12) out.push_back(b);
  }
}

// Whether a corner of a ring lies on another ring, or on its own ring away from its two
// edges: a hole touching the outline, two holes touching, an outline pinched to a point.
bool rings_touch(const map::Polygon& polygon, std::size_t& steps) {
  struct Edge {
    int ring, index;
  };
  using Entry = std::pair<map::Segment, Edge>;
  std::vector<const map::Polygon::ring_type*> rings{&polygon.outer()};
  for (const auto& inner : polygon.inners()) rings.push_back(&inner);
  std::vector<Entry> entries;
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t k = 0; k + 1 < rings[r]->size(); ++k)
      entries.push_back({map::Segment((*rings[r])[k], (*rings[r])[k + 1]),
                         {static_cast<int>(r), static_cast<int>(k)}});
  const bgi::rtree<Entry, bgi::rstar<16>> tree(entries.begin(), entries.end());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const int n = static_cast<int>(rings[r]->size()) - 1;
    for (int k = 0; k < n; ++k) {
      const Point& v = (*rings[r])[k];
      const map::Box near(Point(v.x() - kTol, v.y() - kTol), Point(v.x() + kTol, v.y() + kTol));
      for (auto it = tree.qbegin(bgi::intersects(near)); it != tree.qend(); ++it) {
        ++steps;
        const Edge& e = it->second;
        if (e.ring == static_cast<int>(r) && (e.index == k || e.index == (k + n - 1) % n)) continue;
        if (bg::distance(v, it->first) <= kTol) return true;
      }
    }
  }
  return false;
}

}  // namespace

struct RoomGeodesic::VisibilityGraph {
  using EdgeTree = bgi::rtree<map::Segment, bgi::rstar<16>>;
  const map::Polygon& polygon;
  EdgeTree walls;                          // every ring edge, for the segment test
  std::vector<Point> corners;              // the reflex corners
  std::vector<std::vector<double>> edges;  // corner to corner: length, or infinity if hidden

  VisibilityGraph(const map::Polygon& poly, std::size_t& steps) : polygon(poly) {
    std::vector<map::Segment> segments;
    auto add_edges = [&](const auto& ring) {
      for (std::size_t k = 0; k + 1 < ring.size(); ++k) segments.emplace_back(ring[k], ring[k + 1]);
    };
    add_edges(polygon.outer());
    for (const auto& inner : polygon.inners()) add_edges(inner);
    walls = EdgeTree(segments.begin(), segments.end());
    add_reflex(polygon.outer(), corners);
    for (const auto& inner : polygon.inners()) add_reflex(inner, corners);
    const std::size_t n = corners.size();
    edges.assign(n, std::vector<double>(n, kInf));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (visible(corners[i], corners[j], steps))
          edges[i][j] = edges[j][i] = dist(corners[i], corners[j]);
  }

  // A piece that runs along a slanted wall has a midpoint that rounds to either side of it.
  bool on_wall(const Point& p) const {
    for (auto it = walls.qbegin(bgi::nearest(p, 1)); it != walls.qend(); ++it)
      return bg::distance(p, *it) <= kTol;
    return false;
  }

  bool visible(const Point& a, const Point& b, std::size_t& steps) const {
    // Inside the room (boundary included) when no wall crosses the segment and each piece of
    // it between the ring corners it touches is inside: the piece's midpoint tells. Walls
    // near the segment come from the R-tree, so a test reads a few edges, not the outline.
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double len2 = dx * dx + dy * dy;
    auto orient = [](const Point& p, const Point& q, const Point& r) {
      return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
    };
    const double eps = 1e-9 * std::max(1.0, len2);
    std::vector<double> cuts = {0.0, 1.0};
    for (auto it = walls.qbegin(bgi::intersects(map::Segment(a, b))); it != walls.qend(); ++it) {
      ++steps;
      const Point &p = it->first, &q = it->second;
      const double o1 = orient(a, b, p), o2 = orient(a, b, q);
      const double o3 = orient(p, q, a), o4 = orient(p, q, b);
      if (((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) &&
          ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps)))
        return false;  // a wall crosses it
      for (const Point* v : {&p, &q})
        if (len2 > 0 && std::abs(orient(a, b, *v)) <= eps) {
          const double t = ((v->x() - a.x()) * dx + (v->y() - a.y()) * dy) / len2;
          if (t > 0 && t < 1) cuts.push_back(t);
        }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k + 1] - cuts[k] < 1e-12) continue;
      const double t = 0.5 * (cuts[k] + cuts[k + 1]);
      steps += polygon.outer().size();
      const Point mid(a.x() + t * dx, a.y() + t * dy);
      if (!bg::covered_by(mid, polygon) && !on_wall(mid)) return false;
    }
    return true;
  }
};

RoomGeodesic::RoomGeodesic(const map::RoomContour& room, Method method) : polygon_(room.polygon) {
  std::size_t steps = 0;
  if (method == Method::Mesh) {
    // Rings that meet at a point leave a way through it; the mesh's cells would not (they
    // meet there at a vertex, and a path crosses cells by their edges): those rooms keep
    // the graph.
    if (!rings_touch(polygon_, steps)) {
      mesh_ = std::make_unique<const geometric::NavigationMesh>(map::MultiPolygon{polygon_});
      steps += mesh_->cells().size();
    }
  }
  if (!mesh_) graph_ = std::make_unique<VisibilityGraph>(polygon_, steps);
  steps_ += steps;
}

RoomGeodesic::~RoomGeodesic() = default;

Point RoomGeodesic::into_room(const Point& p, double& step, std::size_t& steps) const {
  step = 0;
  steps += 2 * bg::num_points(polygon_);
  if (bg::covered_by(p, polygon_)) return p;
  Point best = p;
  double d = kInf;
  auto ring_closest = [&](const auto& ring) {
    for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
      const Point q = map::closest_on_segment(p, ring[k], ring[k + 1]);
      if (const double e = dist(p, q); e < d) d = e, best = q;
    }
  };
  ring_closest(polygon_.outer());
  for (const auto& inner : polygon_.inners()) ring_closest(inner);
  step = d;
  return best;
}

double RoomGeodesic::distance(const Point& a0, const Point& b0) const {
  std::size_t steps = 0;
  double sa = 0, sb = 0;
  const Point a = into_room(a0, sa, steps), b = into_room(b0, sb, steps);
  const double d = mesh_ ? mesh_distance(a, b, steps) : graph_distance(a, b, steps);
  steps_ += steps;
  // Two points of one connected room always join; infinity would mean a broken contour.
  return sa + (std::isfinite(d) ? d : dist(a, b)) + sb;
}

double RoomGeodesic::mesh_distance(const Point& a, const Point& b, std::size_t& steps) const {
  const std::optional<geometric::MeshPath> path = geometric::polyanya(*mesh_, a, b);
  if (!path) return kInf;
  steps += static_cast<std::size_t>(path->expanded);
  // Summed as the graph sums its shortest path, corner by corner from a; a corner the path
  // only grazes (it does not turn there) is left out, as the graph's straight line leaves it.
  const std::vector<Point>& p = path->points;
  double total = 0;
  std::size_t last = 0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    if (k + 1 < p.size() && side(p[last], p[k + 1], p[k]) == 0) continue;
    total += dist(p[last], p[k]);
    last = k;
  }
  return total;
}

double RoomGeodesic::graph_distance(const Point& a, const Point& b, std::size_t& steps) const {
  const VisibilityGraph& g = *graph_;
  if (g.visible(a, b, steps)) return dist(a, b);
  // Dijkstra over the corners, from those a sees to those b sees.
  const std::size_t n = g.corners.size();
  std::vector<double> d(n, kInf);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (std::size_t i = 0; i < n; ++i)
    if (g.visible(a, g.corners[i], steps)) open.emplace(d[i] = dist(a, g.corners[i]), i);
  std::vector<char> done(n, 0);
  while (!open.empty()) {
    const std::size_t i = open.top().second;
    open.pop();
    if (done[i]) continue;
    done[i] = 1;
    steps += n;
    for (std::size_t j = 0; j < n; ++j)
      if (!done[j] && d[i] + g.edges[i][j] < d[j]) open.emplace(d[j] = d[i] + g.edges[i][j], j);
  }
  double best = kInf;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(d[i]) && g.visible(g.corners[i], b, steps))
      best = std::min(best, d[i] + dist(g.corners[i], b));
  return best;
}

}  // namespace snav::semantic
