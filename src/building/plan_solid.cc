#include "building/plan_solid.h"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>
#include <vector>

#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

constexpr double kAxisTolerance = 0.5 * M_PI / 180;  // walls this near one direction share it

// The element's box, `grow` metres longer at each end, its corners on a micrometre grid.
map::Polygon snapped_box(Element e, double grow) {
  const map::Point t = e.tangent();
  e.corner = map::Point(e.corner.x() - t.x() * grow, e.corner.y() - t.y() * grow);
  e.length += 2 * grow;
  map::Polygon p = element_box(e);
  for (map::Point& q : p.outer())
    q = map::Point(std::round(q.x() * 1e6) / 1e6, std::round(q.y() * 1e6) / 1e6);
  return p;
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

map::MultiPolygon plan_solid(const std::vector<Element>& boxes, double grow,
                             const sgraph::SourceLocation& file) {
  for (double g : {grow, grow + 0.001}) {
    std::vector<map::Polygon> polys;
    double sum = 0;
    for (const Element& e : boxes) {
      polys.push_back(snapped_box(e, g));
      sum += std::abs(map::bg::area(polys.back()));
    }
    std::vector<const map::Polygon*> parts;
    for (const map::Polygon& b : polys) parts.push_back(&b);
    try {
      const map::MultiPolygon solid = map::union_of(parts);
      bool whole = std::abs(map::bg::area(solid)) <= sum * (1 + 1e-9) + 1e-12;
      const Coverage coverage(solid);
      for (std::size_t k = 0; k < boxes.size() && whole; ++k)
        whole = coverage.covers(element_center(boxes[k]));
      if (whole) return solid;
    } catch (const map::bg::exception&) {
    }
  }
  throw sgraph::SceneError(file, "", "the walls' boxes could not be combined into one plan",
                           "check the walls' coordinates (a degenerate or far-off element?)");
}

}  // namespace snav::building
