#include "snav/building/wall_openings.h"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace snav::building {
namespace {

namespace bg = boost::geometry;

// A wall box by its centre line: from `a` along the unit direction `u` for `length`,
// `thickness` across.
struct CentreLine {
  map::Point a;
  double ux = 0, uy = 0, length = 0, thickness = 0;
  std::size_t index = 0;
};

CentreLine centre_line(const Element& e, std::size_t index) {
  const double t = e.thickness;
  const map::Point tan = e.tangent();
  // The face is at the corner; the box reaches -normal * thickness behind it.
  CentreLine c;
  c.a = map::Point(e.corner.x() - 0.5 * t * e.normal.x(), e.corner.y() - 0.5 * t * e.normal.y());
  c.ux = tan.x();
  c.uy = tan.y();
  c.length = e.length;
  c.thickness = std::abs(t);
  c.index = index;
  return c;
}

}  // namespace

void OpeningSettings::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("opening setting " + what);
  };
  require(std::isfinite(min_width) && min_width > 0, "min_width must be > 0 m");
  require(std::isfinite(max_width) && max_width > min_width, "max_width must exceed min_width");
  require(std::isfinite(max_offset) && max_offset >= 0 && max_offset < 1,
          "max_offset must be in [0, 1) m");
  require(std::isfinite(max_angle_deg) && max_angle_deg >= 0 && max_angle_deg < 45,
          "max_angle_deg must be in [0, 45)");
}

std::vector<Element> doors_in_gaps(const std::vector<Element>& walls,
                                   const OpeningSettings& settings) {
  settings.validate();
  std::vector<CentreLine> lines;
  std::vector<map::Polygon> boxes;
  long long tag = 0;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Element& w = walls[k];
    tag = std::max(tag, w.tag);
    if (w.type != Element::Type::Wall || w.is_face() || !(w.length > 0)) continue;
    lines.push_back(centre_line(w, k));
    boxes.push_back(element_box(w));
  }
  const double cos_max = std::cos(settings.max_angle_deg * M_PI / 180.0);
  // R-trees of the centre lines' and the boxes' envelopes: a piece's partner lies within a
  // door's width past one of its ends, and only boxes near an opening can fill it.
  using Entry = std::pair<map::Box, std::size_t>;
  std::vector<Entry> line_boxes, wall_boxes;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const CentreLine& c = lines[i];
    map::Box b = bg::make_inverse<map::Box>();
    bg::expand(b, c.a);
    bg::expand(b, map::Point(c.a.x() + c.length * c.ux, c.a.y() + c.length * c.uy));
    line_boxes.emplace_back(b, i);
    wall_boxes.emplace_back(bg::return_envelope<map::Box>(boxes[i]), i);
  }
  using Tree = bg::index::rtree<Entry, bg::index::rstar<16>>;
  const Tree line_tree(line_boxes.begin(), line_boxes.end()),
      wall_tree(wall_boxes.begin(), wall_boxes.end());
  auto near = [](const Tree& tree, const map::Box& box, double grow) {
    const map::Box around({box.min_corner().x() - grow, box.min_corner().y() - grow},
                          {box.max_corner().x() + grow, box.max_corner().y() + grow});
    std::vector<std::size_t> out;
    tree.query(
        bg::index::intersects(around),
        boost::make_function_output_iterator([&](const Entry& e) { out.push_back(e.second); }));
    std::sort(out.begin(), out.end());
    return out;
  };
  std::vector<Element> doors;
  std::vector<map::Polygon> openings;  // of the doors kept, and their envelopes
  Tree kept;
  std::set<std::pair<std::size_t, std::size_t>> seen;  // each gap once, from either piece
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const CentreLine& A = lines[i];
    // Past each end of A, the nearest collinear piece within a door's width: the gap to it,
    // on A's line (a nearer piece past that is no door either).
    double gap[2] = {std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
    std::size_t partner[2] = {lines.size(), lines.size()};
    for (std::size_t j :
         near(line_tree, line_boxes[i].first, settings.max_width + settings.max_offset + 1e-6)) {
      if (j == i) continue;
      const CentreLine& B = lines[j];
      if (std::abs(A.ux * B.ux + A.uy * B.uy) < cos_max) continue;
      if (std::abs(A.thickness - B.thickness) > std::max(0.05, 0.25 * A.thickness)) continue;
      const map::Point b0 = B.a, b1(B.a.x() + B.length * B.ux, B.a.y() + B.length * B.uy);
      auto along = [&](const map::Point& p) {
        return (p.x() - A.a.x()) * A.ux + (p.y() - A.a.y()) * A.uy;
      };
      auto across = [&](const map::Point& p) {
        return std::abs((p.x() - A.a.x()) * A.uy - (p.y() - A.a.y()) * A.ux);
      };
      if (across(b0) > settings.max_offset || across(b1) > settings.max_offset) continue;
      const double lo = std::min(along(b0), along(b1)), hi = std::max(along(b0), along(b1));
      if (const double g = lo - A.length; g > 1e-6 && g < gap[1]) gap[1] = g, partner[1] = j;
      if (const double g = -hi; g > 1e-6 && g < gap[0]) gap[0] = g, partner[0] = j;
    }
    for (int side = 0; side < 2; ++side) {
      if (partner[side] == lines.size() || gap[side] < settings.min_width ||
          gap[side] > settings.max_width)
        continue;
      if (!seen.insert(std::minmax(i, partner[side])).second) continue;
      // The opening's box in A's frame: from A's end onwards, or up to A's start.
      const Element& wa = walls[A.index];
      const map::Point tan = wa.tangent();
      const double from = side ? A.length : -gap[side];
      Element d;
      d.type = Element::Type::Door;
      d.tag = ++tag;
      d.normal = wa.normal;
      d.thickness = wa.thickness;
      d.length = gap[side];
      d.corner = map::Point(wa.corner.x() + from * tan.x(), wa.corner.y() + from * tan.y());
      d.where = wa.where;
      d.index = wa.index;
      // A wall across the gap (a T-junction) means no door there.
      const map::Polygon opening = element_box(d);
      const double area = std::abs(bg::area(opening));
      auto overlap = [&](const map::Polygon& other) {
        std::vector<map::Polygon> common;
        bg::intersection(opening, other, common);
        double a = 0;
        for (const map::Polygon& c : common) a += std::abs(bg::area(c));
        return a;
      };
      bool filled = false;
      for (std::size_t k : near(wall_tree, bg::return_envelope<map::Box>(opening), 0.0)) {
        if (k == i || k == partner[side]) continue;
        if ((filled = overlap(boxes[k]) > 0.05 * area)) break;
      }
      if (filled) continue;
      // The same opening seen between other pieces (a wall given as two coincident boxes,
      // one behind each face) is one door.
      bool again = false;
      for (std::size_t k : near(kept, bg::return_envelope<map::Box>(opening), 0.0))
        if ((again = overlap(openings[k]) > 0.5 * std::min(area, std::abs(bg::area(openings[k])))))
          break;
      if (again) continue;
      kept.insert({bg::return_envelope<map::Box>(opening), openings.size()});
      doors.push_back(d);
      openings.push_back(opening);
    }
  }
  return doors;
}

}  // namespace snav::building
