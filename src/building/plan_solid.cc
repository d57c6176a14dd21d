#include "building/plan_solid.h"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <boost/polygon/polygon.hpp>
#include <cmath>
#include <vector>

#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

constexpr double kAxisTolerance = 0.5 * M_PI / 180;  // walls this near one direction share it

namespace gtl = boost::polygon;
using IPoint = gtl::point_data<int>;
using IHoled = gtl::polygon_with_holes_data<int>;
using ISet = gtl::polygon_set_data<int>;

// The element's box, `grow` metres longer at each end.
map::Polygon grown_box(Element e, double grow) {
  const map::Point t = e.tangent();
  e.corner = map::Point(e.corner.x() - t.x() * grow, e.corner.y() - t.y() * grow);
  e.length += 2 * grow;
  return element_box(e);
}

// A ring's corners on the grid, without the closing point and without corners that fall
// together there.
std::vector<IPoint> grid_ring(const PlanGrid& g, const map::Polygon::ring_type& r) {
  std::vector<IPoint> out;
  for (const map::Point& p : r) {
    const IPoint q(g.to_grid(p.x(), g.ox()), g.to_grid(p.y(), g.oy()));
    if (out.empty() || out.back() != q) out.push_back(q);
  }
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

void insert(ISet& set, const PlanGrid& g, const map::Polygon& p) {
  IHoled h;
  const std::vector<IPoint> outer = grid_ring(g, p.outer());
  if (outer.size() < 3) return;
  h.set(outer.begin(), outer.end());
  std::vector<gtl::polygon_data<int>> holes;
  for (const auto& ring : p.inners()) {
    const std::vector<IPoint> pts = grid_ring(g, ring);
    if (pts.size() >= 3) holes.emplace_back(pts.begin(), pts.end());
  }
  h.set_holes(holes.begin(), holes.end());
  set.insert(h);
}

map::Polygon::ring_type world_ring(const PlanGrid& g, const gtl::polygon_data<int>& r) {
  map::Polygon::ring_type out;
  for (const IPoint& q : r) out.emplace_back(g.x(q.x()), g.y(q.y()));
  if (!out.empty()) out.push_back(out.front());
  return out;
}

map::MultiPolygon world(const PlanGrid& g, const ISet& set) {
  std::vector<IHoled> parts;
  set.get(parts);
  map::MultiPolygon out;
  for (const IHoled& h : parts) {
    map::Polygon p;
    p.outer() = world_ring(g, gtl::polygon_data<int>(h.begin(), h.end()));
    for (auto it = h.begin_holes(); it != h.end_holes(); ++it)
      p.inners().push_back(world_ring(g, *it));
    map::bg::correct(p);
    out.push_back(std::move(p));
  }
  return out;
}

// Whether points lie in a union of polygons with many holes (a floor's walls enclose a room
// in each): each polygon's outer ring, then only the holes whose box holds the point (an
// R-tree of the holes' boxes), so that a test costs the outline and a few holes, not every
// ring of the plan.
class Coverage {
 public:
  explicit Coverage(const map::MultiPolygon& mp) {
    std::vector<Entry> outer_boxes, hole_boxes;
    for (const map::Polygon& p : mp) {
      map::Polygon outer;
      outer.outer() = p.outer();
      outer_boxes.emplace_back(map::bg::return_envelope<map::Box>(outer), outers_.size());
      outers_.push_back(std::move(outer));
      for (const auto& ring : p.inners()) {
        map::Polygon hole;
        hole.outer().assign(ring.begin(), ring.end());
        map::bg::correct(hole);
        hole_boxes.emplace_back(map::bg::return_envelope<map::Box>(hole), holes_.size());
        holes_.push_back(std::move(hole));
        owner_.push_back(outers_.size() - 1);
      }
    }
    outer_tree_ = Tree(outer_boxes.begin(), outer_boxes.end());
    hole_tree_ = Tree(hole_boxes.begin(), hole_boxes.end());
  }

  bool covers(const map::Point& q) const {
    bool in = false;
    outer_tree_.query(map::bg::index::intersects(q),
                      boost::make_function_output_iterator([&](const Entry& o) {
                        if (in || !map::bg::covered_by(q, outers_[o.second])) return;
                        // A point strictly inside one of its holes is not in the polygon; on its
                        // edge it is.
                        bool holed = false;
                        hole_tree_.query(map::bg::index::intersects(q),
                                         boost::make_function_output_iterator([&](const Entry& h) {
                                           holed = holed || (owner_[h.second] == o.second &&
                                                             map::bg::within(q, holes_[h.second]));
                                         }));
                        in = !holed;
                      }));
    return in;
  }

 private:
  using Entry = std::pair<map::Box, std::size_t>;
  using Tree = map::bg::index::rtree<Entry, map::bg::index::rstar<16>>;
  std::vector<map::Polygon> outers_, holes_;
  std::vector<std::size_t> owner_;  // per hole, its polygon
  Tree outer_tree_, hole_tree_;
};

}  // namespace

PlanFrame::PlanFrame(const std::vector<Element>& walls) {
  // Each wall's direction folded into [0, 90) degrees, as an angle on the circle of 4x.
  const std::size_t n = walls.size();
  if (n == 0) return;
  const double window = 4 * kAxisTolerance, turn = 2 * M_PI;
  std::vector<double> fold(n);
  for (std::size_t i = 0; i < n; ++i) {
    fold[i] = std::fmod(4 * std::atan2(walls[i].normal.y(), walls[i].normal.x()), turn);
    if (fold[i] < 0) fold[i] += turn;
  }
  // The walls in the order of their angle, three turns round (so that a window about any
  // angle is one run), with running sums of length and of length times cos and sin.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return fold[a] < fold[b]; });
  std::vector<double> angle(3 * n);
  std::vector<double> length(3 * n + 1, 0.0), cosine(3 * n + 1, 0.0), sine(3 * n + 1, 0.0);
  for (std::size_t k = 0; k < 3 * n; ++k) {
    const std::size_t j = order[k % n];
    angle[k] = fold[j] + (static_cast<double>(k / n) - 1.0) * turn;
    length[k + 1] = length[k] + walls[j].length;
    cosine[k + 1] = cosine[k] + walls[j].length * std::cos(fold[j]);
    sine[k + 1] = sine[k] + walls[j].length * std::sin(fold[j]);
  }
  // The direction most wall length shares (within the tolerance either side; the first wall
  // of the file on a tie), then the mean of the walls that share it.
  double best = -1, c4 = 1, s4 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto lo = static_cast<std::size_t>(
        std::upper_bound(angle.begin(), angle.end(), fold[i] - window) - angle.begin());
    const auto hi = static_cast<std::size_t>(
        std::lower_bound(angle.begin(), angle.end(), fold[i] + window) - angle.begin());
    const double total = length[hi] - length[lo];
    if (total > best) best = total, c4 = cosine[hi] - cosine[lo], s4 = sine[hi] - sine[lo];
  }
  const double theta = 0.25 * std::atan2(s4, c4);
  c_ = std::cos(theta);
  s_ = std::sin(theta);
}

Element PlanFrame::to_local(Element e) const {
  e.corner = turn(e.corner, -s_);
  e.normal = turn(e.normal, -s_);
  return e;
}

map::Point PlanFrame::to_world(const map::Point& p) const { return turn(p, s_); }

map::Polygon PlanFrame::to_world(const map::Polygon& p) const {
  map::Polygon out;
  for (const map::Point& q : p.outer()) out.outer().push_back(to_world(q));
  for (const auto& h : p.inners()) {
    out.inners().emplace_back();
    for (const map::Point& q : h) out.inners().back().push_back(to_world(q));
  }
  return out;
}

map::Point PlanFrame::turn(const map::Point& p, double s) const {
  return {c_ * p.x() - s * p.y(), s * p.x() + c_ * p.y()};
}

PlanGrid::PlanGrid(const map::Box& extent) {
  // Coordinates about the centre up to 2^29 leave the scanline's products of differences
  // exact in its extended precision.
  constexpr double kReach = 536870912.0;
  double half = 1;
  if (extent.min_corner().x() <= extent.max_corner().x() &&
      extent.min_corner().y() <= extent.max_corner().y()) {
    ox_ = std::round(0.5 * (extent.min_corner().x() + extent.max_corner().x()));
    oy_ = std::round(0.5 * (extent.min_corner().y() + extent.max_corner().y()));
    half += std::max({ox_ - extent.min_corner().x(), extent.max_corner().x() - ox_,
                      oy_ - extent.min_corner().y(), extent.max_corner().y() - oy_});
  }
  while (half * scale_ > kReach && scale_ > 1e4) scale_ /= 10;
}

int PlanGrid::to_grid(double v, double origin) const {
  const double q = std::round((v - origin) * scale_);
  return static_cast<int>(std::clamp(q, -2147483647.0, 2147483647.0));
}

map::MultiPolygon PlanGrid::union_of(const std::vector<map::Polygon>& parts) const {
  ISet set;
  for (const map::Polygon& p : parts) insert(set, *this, p);
  return world(*this, set);
}

map::MultiPolygon PlanGrid::difference(const map::Polygon& a, const map::MultiPolygon& b) const {
  using namespace gtl::operators;
  ISet sa, sb;
  insert(sa, *this, a);
  for (const map::Polygon& p : b) insert(sb, *this, p);
  sa -= sb;
  return world(*this, sa);
}

map::MultiPolygon PlanGrid::intersection(const map::MultiPolygon& a, const map::Polygon& b) const {
  using namespace gtl::operators;
  ISet sa, sb;
  for (const map::Polygon& p : a) insert(sa, *this, p);
  insert(sb, *this, b);
  sa &= sb;
  return world(*this, sa);
}

PlanSolid plan_solid(const std::vector<Element>& boxes, double grow, double margin,
                     const sgraph::SourceLocation& file) {
  std::vector<map::Polygon> polys;
  map::Box extent = map::bg::make_inverse<map::Box>();
  for (const Element& e : boxes) {
    polys.push_back(grown_box(e, grow));
    map::bg::expand(extent, map::bg::return_envelope<map::Box>(polys.back()));
  }
  if (!boxes.empty())
    extent = map::Box({extent.min_corner().x() - margin, extent.min_corner().y() - margin},
                      {extent.max_corner().x() + margin, extent.max_corner().y() + margin});
  PlanSolid out{PlanGrid(extent), {}};
  // The boxes as the grid holds them, for the check of the union's area.
  double sum = 0;
  for (map::Polygon& p : polys) {
    for (map::Point& q : p.outer())
      q = map::Point(out.grid.x(out.grid.to_grid(q.x(), out.grid.ox())),
                     out.grid.y(out.grid.to_grid(q.y(), out.grid.oy())));
    sum += std::abs(map::bg::area(p));
  }
  out.solid = out.grid.union_of(polys);
  bool whole = std::abs(map::bg::area(out.solid)) <= sum * (1 + 1e-9) + 1e-9;
  const Coverage coverage(out.solid);
  for (std::size_t k = 0; k < boxes.size() && whole; ++k)
    whole = coverage.covers(element_center(boxes[k]));
  if (!whole)
    throw sgraph::SceneError(file, "", "the walls' boxes could not be combined into one plan",
                             "check the walls' coordinates (a degenerate or far-off element?)");
  return out;
}

}  // namespace snav::building
