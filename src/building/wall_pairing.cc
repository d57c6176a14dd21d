#include "snav/building/wall_pairing.h"

#include <algorithm>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace snav::building {
namespace {

namespace bg = boost::geometry;

double dot(const map::Point& a, const map::Point& b) { return a.x() * b.x() + a.y() * b.y(); }
map::Point sub(const map::Point& a, const map::Point& b) { return {a.x() - b.x(), a.y() - b.y()}; }
map::Point along(const map::Point& p, const map::Point& dir, double s) {
  return {p.x() + dir.x() * s, p.y() + dir.y() * s};
}

// Where face `b` lies as seen from face `a`: how far behind `a` (along -normal, at b's
// middle) and the interval it covers along a's tangent.
struct Relative {
  double gap = 0;
  double lo = 0, hi = 0;
};

Relative relative(const Element& a, const Element& b) {
  const map::Point ta = a.tangent(), tb = b.tangent();
  const map::Point b_end = along(b.corner, tb, b.length);
  const map::Point b_mid = along(b.corner, tb, 0.5 * b.length);
  const double s1 = dot(ta, sub(b.corner, a.corner)), s2 = dot(ta, sub(b_end, a.corner));
  return {-dot(a.normal, sub(b_mid, a.corner)), std::min(s1, s2), std::max(s1, s2)};
}

Element wall_from_face(const Element& face, double lo, double hi, double thickness) {
  Element w = face;
  w.corner = along(face.corner, face.tangent(), lo);
  w.length = hi - lo;
  w.thickness = thickness;
  return w;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("pairing setting " + what);
}

}  // namespace

void PairingSettings::validate() const {
  require(std::isfinite(max_angle_deg) && max_angle_deg > 0 && max_angle_deg <= 30,
          "max_angle_deg must be in (0, 30] degrees");
  require(std::isfinite(min_gap) && min_gap >= 0, "min_gap must be >= 0 m");
  require(std::isfinite(max_gap) && max_gap > min_gap && max_gap <= 5,
          "max_gap must be in (min_gap, 5] m");
  require(std::isfinite(min_overlap) && min_overlap >= 0, "min_overlap must be >= 0 m");
  require(std::isfinite(default_thickness) && default_thickness > 0 && default_thickness <= 2,
          "default_thickness must be in (0, 2] m");
}

PairedWalls pair_faces(const std::vector<Element>& elements, const PairingSettings& st) {
  st.validate();
  PairedWalls out;
  std::vector<const Element*> faces;
  for (const Element& e : elements) {
    if (e.type != Element::Type::Wall) continue;
    if (e.is_face())
      faces.push_back(&e);
    else
      out.walls.push_back(e);
  }
  const double min_cos = std::cos(st.max_angle_deg * M_PI / 180.0);
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> partner(faces.size(), kNone);
  std::vector<Relative> rel(faces.size());
  // A partner overlaps the face along the wall, its middle at most max_gap behind it, and it
  // turns by at most max_angle: where it overlaps, it lies within max_gap + its length times
  // the angle's tangent of the face. An R-tree of the faces' boxes finds those near enough.
  using Entry = std::pair<map::Box, std::size_t>;
  std::vector<Entry> boxes;
  double longest = 0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Element& f = *faces[i];
    map::Box b = map::bg::make_inverse<map::Box>();
    map::bg::expand(b, f.corner);
    map::bg::expand(b, along(f.corner, f.tangent(), f.length));
    boxes.emplace_back(b, i);
    longest = std::max(longest, f.length);
  }
  const bg::index::rtree<Entry, bg::index::rstar<16>> tree(boxes.begin(), boxes.end());
  const double reach = st.max_gap + longest * std::tan(st.max_angle_deg * M_PI / 180.0) + 1e-6;
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Element& a = *faces[i];
    double best_gap = std::numeric_limits<double>::infinity();
    const map::Box& b = boxes[i].first;
    const map::Box around({b.min_corner().x() - reach, b.min_corner().y() - reach},
                          {b.max_corner().x() + reach, b.max_corner().y() + reach});
    near.clear();
    tree.query(
        bg::index::intersects(around),
        boost::make_function_output_iterator([&](const Entry& e) { near.push_back(e.second); }));
    std::sort(near.begin(), near.end());  // the first of equally near partners wins, as listed
    for (std::size_t j : near) {
      if (j == i || dot(a.normal, faces[j]->normal) > -min_cos) continue;
      const Relative r = relative(a, *faces[j]);
      const double overlap = std::min(a.length, r.hi) - std::max(0.0, r.lo);
      if (r.gap < st.min_gap || r.gap > st.max_gap || overlap < st.min_overlap) continue;
      if (r.gap < best_gap) {
        best_gap = r.gap;
        partner[i] = j;
        rel[i] = r;
      }
    }
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Element& a = *faces[i];
    const std::size_t j = partner[i];
    if (j == kNone) {
      ++out.unpaired;
      out.walls.push_back(wall_from_face(a, 0, a.length, st.default_thickness));
      continue;
    }
    ++out.paired;
    if (partner[j] == i) {
      if (j < i) continue;  // made with its partner
      out.walls.push_back(
          wall_from_face(a, std::min(0.0, rel[i].lo), std::max(a.length, rel[i].hi), rel[i].gap));
    } else {
      out.walls.push_back(wall_from_face(a, 0, a.length, rel[i].gap));
    }
  }
  return out;
}

}  // namespace snav::building
