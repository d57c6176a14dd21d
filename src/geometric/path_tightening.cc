#include "snav/geometric/path_tightening.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "snav/geometric/geometric_planner.h"

namespace snav::geometric {

using map::Point;

namespace {

Point lerp(const Point& a, const Point& b, double t) {
  return Point(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
}

double dist(const Point& a, const Point& b) { return std::hypot(b.x() - a.x(), b.y() - a.y()); }

// Adds the midpoint of every segment at least `min_segment` long that ends at a turn (an
// interior vertex): each level halves the spacing where the path bends.
std::vector<Point> subdivide_turns(const std::vector<Point>& p, double min_segment) {
  std::vector<Point> out{p.front()};
  for (std::size_t k = 1; k < p.size(); ++k) {
    const bool at_turn = k > 1 || k + 1 < p.size();
    if (at_turn && dist(p[k - 1], p[k]) >= min_segment) out.push_back(lerp(p[k - 1], p[k], 0.5));
    out.push_back(p[k]);
  }
  return out;
}

// Moves each active interior vertex towards the chord of its neighbours, halving the move
// until both of its motions are valid. A vertex stays active while it or a neighbour moved
// in the last pass (one that is pressed against a corner costs its failed tries only once);
// returns whether anything moved.
bool relax(std::vector<Point>& p, std::vector<char>& active, const SegmentTest& clear,
           int bisections) {
  std::vector<char> moved(p.size(), 0);
  bool any = false;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    if (!active[k]) continue;
    // Towards the point of the chord closest to the vertex: |u-x| + |x-w| is convex and
    // smallest on the chord, so the path can only get shorter on the way.
    const Point target = map::closest_on_segment(p[k], p[k - 1], p[k + 1]);
    double t = 1;
    for (int i = 0; i <= bisections; ++i, t *= 0.5) {
      const Point q = lerp(p[k], target, t);
      if (dist(q, p[k]) < 1e-6) break;
      if (clear(p[k - 1], q) && clear(q, p[k + 1])) {
        p[k] = q;
        moved[k] = 1;
        any = true;
        break;
      }
    }
  }
  for (std::size_t k = 1; k + 1 < p.size(); ++k)
    active[k] = moved[k - 1] || moved[k] || moved[k + 1];
  return any;
}

}  // namespace

void TightenSettings::validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("tightening setting " + what);
  };
  if (levels < 0 || levels > 20)
    fail("levels = " + std::to_string(levels) + ": must be in [0, 20]");
  if (sweeps < 0 || sweeps > 10000)
    fail("sweeps = " + std::to_string(sweeps) + ": must be in [0, 10000]");
  if (bisections < 0 || bisections > 30)
    fail("bisections = " + std::to_string(bisections) + ": must be in [0, 30]");
  if (!(std::isfinite(min_segment) && min_segment > 0))
    fail("min_segment = " + std::to_string(min_segment) + " m: must be > 0");
}

std::vector<Point> string_pull(const std::vector<Point>& path, const SegmentTest& clear) {
  if (path.size() < 3) return path;
  std::vector<Point> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = i + 1;
    while (j + 1 < path.size() && clear(path[i], path[j + 1])) ++j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

std::vector<Point> tighten_path(const std::vector<Point>& path, const SegmentTest& clear,
                                const TightenSettings& s, const Deadline& deadline) {
  s.validate();
  auto late = [&] { return deadline && std::chrono::steady_clock::now() >= *deadline; };
  std::vector<Point> p = string_pull(path, clear);
  // Coarse to fine: the few vertices pulling leaves move first (far, towards the corners
  // they wrap), then each level halves the spacing so the path can follow the arc round
  // each corner; a relaxation pass only moves vertices a little, so it converges within a
  // few passes at each level.
  for (int level = 0; level < s.levels && p.size() > 2 && !late(); ++level) {
    if (level > 0) p = subdivide_turns(p, s.min_segment);
    std::vector<char> active(p.size(), 1);
    for (int k = 0; k < s.sweeps && !late(); ++k)
      if (!relax(p, active, clear, s.bisections)) break;
  }
  p = string_pull(p, clear);
  return path_length(p) <= path_length(path) ? p : path;
}

}  // namespace snav::geometric
