#include "geometric/visibility_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "snav/geometric/exact_optimum.h"
#include "geometric/mesh_geometry.h"

namespace snav::geometric {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using map::Point;
using map::Segment;

namespace {

// True when segments ab and cd cross at a point interior to both (touching at an end
// point, or running along each other, is not a crossing: visible() cuts the segment there).
bool properly_cross(const Point& a, const Point& b, const Point& c, const Point& d) {
  constexpr double eps = 1e-12;
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
         ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

}  // namespace

VisibilityGraph::VisibilityGraph(const map::MultiPolygon& free, double radius, int ppc)
    : shrunk_(shrink_free_space(free, radius, ppc)) {
  std::vector<Segment> segs;
  // Reflex vertices of the shrunk space (where it bends around an obstacle corner) are the
  // only ones a shortest path can turn at.
  auto add_ring = [&](const map::Polygon::ring_type& ring) {
    const std::size_t n = ring.size() - 1;  // closed ring
    for (std::size_t k = 0; k < n; ++k) {
      segs.emplace_back(ring[k], ring[k + 1]);
      const Point& prev = ring[(k + n - 1) % n];
      const Point& cur = ring[k];
      const Point& next = ring[k + 1];
      // Outer rings run clockwise and holes counter-clockwise, the free space on the right
      // of both: a left turn is a reflex corner of the free space.
      if (cross(prev, cur, next) > 1e-14) vertices_.push_back({cur, prev, next});
    }
  };
  for (const map::Polygon& p : shrunk_) {
    if (p.outer().size() > 3) add_ring(p.outer());
    for (const auto& in : p.inners())
      if (in.size() > 3) add_ring(in);
  }
  boundary_ = SegmentTree(segs.begin(), segs.end());
  for (const Segment& e : segs) max_x_ = std::max({max_x_, e.first.x(), e.second.x()});
  adjacency_.resize(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    for (std::size_t j = i + 1; j < vertices_.size(); ++j) {
      const Vertex &u = vertices_[i], &v = vertices_[j];
      if (leaves_inward(u, v.p) && leaves_inward(v, u.p) && visible(u.p, v.p)) {
        const double w = bg::distance(u.p, v.p);
        adjacency_[i].emplace_back(static_cast<int>(j), w);
        adjacency_[j].emplace_back(static_cast<int>(i), w);
      }
    }
}

// Even-odd ray cast to +x over the boundary's index; a point on an edge is inside.
bool VisibilityGraph::has_clearance(const Point& p) const {
  const map::Box ray(Point(p.x() - kPointTolerance, p.y()), Point(max_x_ + 1, p.y()));
  bool inside = false;
  for (auto it = boundary_.qbegin(bgi::intersects(ray)); it != boundary_.qend(); ++it) {
    const Point &c = it->first, &d = it->second;
    if (orientation(c, d, p) == 0 && bg::distance(p, *it) <= kPointTolerance) return true;
    if ((c.y() > p.y()) != (d.y() > p.y()) &&
        c.x() + (p.y() - c.y()) * (d.x() - c.x()) / (d.y() - c.y()) > p.x())
      inside = !inside;
  }
  return inside;
}

// At a reflex vertex the outside is the convex cone between the two ring edges: a segment
// leaves into the free space unless it points strictly into that cone.
bool VisibilityGraph::leaves_inward(const Vertex& v, const Point& towards) const {
  const double ux = v.prev.x() - v.p.x(), uy = v.prev.y() - v.p.y();
  const double wx = v.next.x() - v.p.x(), wy = v.next.y() - v.p.y();
  const double dx = towards.x() - v.p.x(), dy = towards.y() - v.p.y();
  const double uw = ux * wy - uy * wx, ud = ux * dy - uy * dx, dw = dx * wy - dy * wx;
  constexpr double eps = 1e-14;
  const bool inside_cone = uw > 0 ? (ud > eps && dw > eps) : (ud < -eps && dw < -eps);
  return !inside_cone;
}

// The boundary cuts a-b where the two meet: at crossings (then it is not visible), at
// vertices it touches, at the ends of edges along it. Between two cuts the segment is
// inside or outside whole, and the piece's midpoint says which.
bool VisibilityGraph::visible(const Point& a, const Point& b) const {
  const double dx = b.x() - a.x(), dy = b.y() - a.y(), l2 = dx * dx + dy * dy;
  std::vector<double> cuts = {0.0, 1.0};
  auto cut_at = [&](const Point& p) {
    if (l2 > 0 && orientation(a, b, p) == 0) {
      const double t = ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / l2;
      if (t > 0 && t < 1) cuts.push_back(t);
    }
  };
  for (auto it = boundary_.qbegin(bgi::intersects(Segment(a, b))); it != boundary_.qend(); ++it) {
    if (properly_cross(a, b, it->first, it->second)) return false;
    cut_at(it->first);
    cut_at(it->second);
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double t = 0.5 * (cuts[k] + cuts[k + 1]);
    if (!has_clearance(Point(a.x() + t * dx, a.y() + t * dy))) return false;
  }
  return true;
}

std::optional<double> VisibilityGraph::shortest(const Point& s, const Point& g,
                                                std::vector<Point>* path) const {
  if (!has_clearance(s) || !has_clearance(g)) return std::nullopt;
  if (visible(s, g)) {
    if (path) *path = {s, g};
    return bg::distance(s, g);
  }
  // Dijkstra over the reflex vertices plus start (index n) and goal (n + 1).
  const int n = static_cast<int>(vertices_.size()), S = n, G = n + 1;
  std::vector<std::vector<std::pair<int, double>>> extra(2);
  std::vector<double> to_goal(n, -1);
  for (int i = 0; i < n; ++i) {
    const Vertex& v = vertices_[i];
    if (leaves_inward(v, s) && visible(s, v.p)) extra[0].emplace_back(i, bg::distance(s, v.p));
    if (leaves_inward(v, g) && visible(v.p, g)) to_goal[i] = bg::distance(v.p, g);
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n + 2, inf);
  std::vector<int> parent(n + 2, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[S] = 0;
  open.emplace(0.0, S);
  while (!open.empty()) {
    // Plain variables, not a structured binding: C++17 lambdas cannot capture those.
    const double d = open.top().first;
    const int u = open.top().second;
    open.pop();
    if (d > dist[u]) continue;
    if (u == G) break;
    auto relax = [&](int v, double w) {
      if (d + w < dist[v]) {
        dist[v] = d + w;
        parent[v] = u;
        open.emplace(dist[v], v);
      }
    };
    if (u == S) {
      for (const auto& [v, w] : extra[0]) relax(v, w);
    } else {
      for (const auto& [v, w] : adjacency_[u]) relax(v, w);
      if (to_goal[u] >= 0) relax(G, to_goal[u]);
    }
  }
  if (!std::isfinite(dist[G])) return std::nullopt;
  if (path) {
    path->clear();
    for (int v = G; v != -1; v = parent[v])
      path->push_back(v == S ? s : v == G ? g : vertices_[v].p);
    std::reverse(path->begin(), path->end());
  }
  return dist[G];
}

}  // namespace snav::geometric
