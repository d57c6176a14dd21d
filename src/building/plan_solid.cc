#include "building/plan_solid.h"

#include <cmath>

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

}  // namespace

PlanFrame::PlanFrame(const std::vector<Element>& walls) {
  // Each wall's direction folded into [0, 90) degrees, as a point on the circle of 4x.
  std::vector<double> fold;
  for (const Element& w : walls) fold.push_back(4 * std::atan2(w.normal.y(), w.normal.x()));
  auto near = [](double a, double b) { return std::cos(a - b) > std::cos(4 * kAxisTolerance); };
  // The direction most wall length shares, then the mean of the walls that share it.
  double best = -1, c4 = 1, s4 = 0;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    double length = 0, c = 0, s = 0;
    for (std::size_t j = 0; j < walls.size(); ++j)
      if (near(fold[i], fold[j])) {
        length += walls[j].length;
        c += walls[j].length * std::cos(fold[j]);
        s += walls[j].length * std::sin(fold[j]);
      }
    if (length > best) best = length, c4 = c, s4 = s;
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
      for (std::size_t k = 0; k < boxes.size() && whole; ++k)
        whole = map::bg::covered_by(element_center(boxes[k]), solid);
      if (whole) return solid;
    } catch (const map::bg::exception&) {
    }
  }
  throw sgraph::SceneError(file, "", "the walls' boxes could not be combined into one plan",
                           "check the walls' coordinates (a degenerate or far-off element?)");
}

}  // namespace snav::building
