#include "snav/building/wall_openings.h"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "building/door_room_ids.h"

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

// The area two convex polygons (boxes) share: one clipped by each edge of the other
// (Sutherland-Hodgman). Boost.Geometry's intersection, without rescaling, can answer a
// whole box for two that only touch along an edge, as the pieces either side of an opening
// given face by face do.
double convex_overlap(const map::Polygon& a, const map::Polygon& b) {
  std::vector<map::Point> poly(a.outer().begin(), a.outer().end());
  if (!poly.empty()) poly.pop_back();  // closed
  const auto& clip = b.outer();
  const double sign = bg::area(b) >= 0 ? -1.0 : 1.0;  // clockwise: inside on the right
  for (std::size_t e = 0; e + 1 < clip.size() && !poly.empty(); ++e) {
    const map::Point p = clip[e], q = clip[e + 1];
    auto side = [&](const map::Point& v) {
      return sign * ((q.x() - p.x()) * (v.y() - p.y()) - (q.y() - p.y()) * (v.x() - p.x()));
    };
    std::vector<map::Point> next;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const map::Point& u = poly[k];
      const map::Point& v = poly[(k + 1) % poly.size()];
      const double su = side(u), sv = side(v);
      if (su >= 0) next.push_back(u);
      if ((su > 0 && sv < 0) || (su < 0 && sv > 0)) {
        const double t = su / (su - sv);
        next.emplace_back(u.x() + t * (v.x() - u.x()), u.y() + t * (v.y() - u.y()));
      }
    }
    poly.swap(next);
  }
  double twice = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const map::Point& u = poly[k];
    const map::Point& v = poly[(k + 1) % poly.size()];
    twice += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * std::abs(twice);
}

// The extent of `box` along the door's tangent and normal, measured from its corner.
struct Span {
  double s0 = 1e300, s1 = -1e300, h0 = 1e300, h1 = -1e300;
};

Span span_in(const Element& door, const map::Polygon& box) {
  const map::Point t = door.tangent();
  Span sp;
  for (const map::Point& p : box.outer()) {
    const double dx = p.x() - door.corner.x(), dy = p.y() - door.corner.y();
    const double s = dx * t.x() + dy * t.y(), h = dx * door.normal.x() + dy * door.normal.y();
    sp.s0 = std::min(sp.s0, s), sp.s1 = std::max(sp.s1, s);
    sp.h0 = std::min(sp.h0, h), sp.h1 = std::max(sp.h1, h);
  }
  return sp;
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
  require(std::isfinite(max_apart) && max_apart >= 0 && max_apart <= 1,
          "max_apart must be in [0, 1] m");
}

std::vector<Element> doors_in_gaps(const std::vector<Element>& walls,
                                   const OpeningSettings& settings) {
  settings.validate();
  std::vector<CentreLine> lines;
  std::vector<map::Polygon> boxes;
  std::set<sgraph::Id> tags;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Element& w = walls[k];
    tags.insert(w.tag);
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
      d.normal = wa.normal;
      d.thickness = wa.thickness;
      d.length = gap[side];
      d.corner = map::Point(wa.corner.x() + from * tan.x(), wa.corner.y() + from * tan.y());
      d.where = wa.where;
      d.index = wa.index;
      // A wall across the gap (a T-junction) means no door there.
      const map::Polygon opening = element_box(d);
      const double area = std::abs(bg::area(opening));
      auto overlap = [&](const map::Polygon& other) { return convex_overlap(opening, other); };
      bool filled = false;
      for (std::size_t k : near(wall_tree, bg::return_envelope<map::Box>(opening), 0.0)) {
        if (k == i || k == partner[side]) continue;
        if ((filled = overlap(boxes[k]) > 0.05 * area)) break;
      }
      if (filled) continue;
      // The same opening seen between other pieces (a wall given as two boxes, one behind
      // each face, coincident or side by side) is one door: the kept one grows across to
      // span both, so that it closes the whole opening and its centre is the wall's.
      const map::Box env = bg::return_envelope<map::Box>(opening);
      bool again = false;
      for (std::size_t k : near(kept, env, settings.max_apart)) {
        Element& other = doors[k];
        if (std::abs(other.normal.x() * d.normal.x() + other.normal.y() * d.normal.y()) < cos_max)
          continue;
        const Span a = span_in(other, openings[k]), b = span_in(other, opening);
        const double along = std::min(a.s1, b.s1) - std::max(a.s0, b.s0);
        const double apart = std::max(a.h0, b.h0) - std::min(a.h1, b.h1);
        if (along < 0.5 * std::min(a.s1 - a.s0, b.s1 - b.s0) || apart > settings.max_apart)
          continue;
        const double s0 = std::min(a.s0, b.s0), s1 = std::max(a.s1, b.s1);
        const double h0 = std::min(a.h0, b.h0), h1 = std::max(a.h1, b.h1);
        const map::Point t = other.tangent(), n = other.normal;
        kept.remove(std::make_pair(bg::return_envelope<map::Box>(openings[k]), k));
        other.corner = map::Point(other.corner.x() + s0 * t.x() + h1 * n.x(),
                                  other.corner.y() + s0 * t.y() + h1 * n.y());
        other.length = s1 - s0;
        other.thickness = h1 - h0;
        openings[k] = element_box(other);
        kept.insert({bg::return_envelope<map::Box>(openings[k]), k});
        again = true;
        break;
      }
      if (again) continue;
      kept.insert({env, openings.size()});
      doors.push_back(d);
      openings.push_back(opening);
    }
  }
  // Numbered once found: a plan may hold the largest TAG, and one past it would wrap round.
  const std::vector<sgraph::Id> fresh = fresh_ids(doors.size(), tags);
  for (std::size_t k = 0; k < doors.size(); ++k) doors[k].tag = fresh[k];
  return doors;
}

}  // namespace snav::building
