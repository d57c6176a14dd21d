#include "snav/building/wall_openings.h"

#include <algorithm>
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
  std::vector<Element> doors;
  std::set<std::pair<std::size_t, std::size_t>> seen;  // each gap once, from either piece
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const CentreLine& A = lines[i];
    // Past each end of A, the nearest collinear piece: the gap to it, on A's line.
    double gap[2] = {std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
    std::size_t partner[2] = {lines.size(), lines.size()};
    for (std::size_t j = 0; j < lines.size(); ++j) {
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
      bool filled = false;
      for (std::size_t k = 0; k < boxes.size() && !filled; ++k) {
        if (k == i || k == partner[side]) continue;
        std::vector<map::Polygon> common;
        bg::intersection(opening, boxes[k], common);
        double area = 0;
        for (const map::Polygon& c : common) area += std::abs(bg::area(c));
        filled = area > 0.05 * std::abs(bg::area(opening));
      }
      if (!filled) doors.push_back(d);
    }
  }
  return doors;
}

}  // namespace snav::building
