#include "building/cell_outline.h"

#include <cmath>
#include <cstdint>

namespace snav::building {
namespace {

double distance_to_line(const map::Point& p, const map::Point& a, const map::Point& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double len = std::hypot(dx, dy);
  if (len < 1e-12) return std::hypot(p.x() - a.x(), p.y() - a.y());
  return std::abs(dx * (p.y() - a.y()) - dy * (p.x() - a.x())) / len;
}

// Douglas-Peucker on ring[i..j] (indices mod n), appending the kept points after i, j excluded.
void simplify_chain(const std::vector<map::Point>& ring, std::size_t i, std::size_t j,
                    double tolerance, std::vector<map::Point>& out) {
  const std::size_t n = ring.size();
  double worst = -1;
  std::size_t at = i;
  for (std::size_t k = (i + 1) % n; k != j; k = (k + 1) % n) {
    const double d = distance_to_line(ring[k], ring[i], ring[j]);
    if (d > worst) {
      worst = d;
      at = k;
    }
  }
  if (worst > tolerance) {
    simplify_chain(ring, i, at, tolerance, out);
    out.push_back(ring[at]);
    simplify_chain(ring, at, j, tolerance, out);
  }
}

}  // namespace

int separate_corners(std::vector<char>& mask, int w, int h) {
  auto in = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && mask[static_cast<std::size_t>(y) * w + x];
  };
  auto degree = [&](int x, int y) {
    return in(x - 1, y) + in(x + 1, y) + in(x, y - 1) + in(x, y + 1);
  };
  int cleared = 0;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int y = -1; y < h; ++y) {
      for (int x = -1; x < w; ++x) {
        const bool a = in(x, y), b = in(x + 1, y), c = in(x, y + 1), d = in(x + 1, y + 1);
        int cx = 0, cy = 0, ox = 0, oy = 0;
        if (a && d && !b && !c) {
          cx = x, cy = y, ox = x + 1, oy = y + 1;
        } else if (b && c && !a && !d) {
          cx = x + 1, cy = y, ox = x, oy = y + 1;
        } else {
          continue;
        }
        // Clear the less anchored of the two.
        if (degree(ox, oy) < degree(cx, cy)) cx = ox, cy = oy;
        mask[static_cast<std::size_t>(cy) * w + cx] = 0;
        ++cleared;
        changed = true;
      }
    }
  }
  return cleared;
}

std::vector<std::vector<map::Point>> trace_rings(const std::vector<char>& mask, int w, int h) {
  const std::int64_t W = w + 1;
  auto vertex = [&](int x, int y) { return static_cast<std::int64_t>(y) * W + x; };
  auto in = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && mask[static_cast<std::size_t>(y) * w + x];
  };
  // Each boundary edge directed with the region on its left; without diagonal corners every
  // lattice vertex starts at most one edge.
  std::vector<std::int64_t> next(static_cast<std::size_t>(W) * (h + 1), -1);
  std::vector<std::int64_t> starts;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!in(x, y)) continue;
      if (!in(x, y - 1)) next[vertex(x, y)] = vertex(x + 1, y), starts.push_back(vertex(x, y));
      if (!in(x + 1, y)) next[vertex(x + 1, y)] = vertex(x + 1, y + 1), starts.push_back(vertex(x + 1, y));
      if (!in(x, y + 1)) next[vertex(x + 1, y + 1)] = vertex(x, y + 1), starts.push_back(vertex(x + 1, y + 1));
      if (!in(x - 1, y)) next[vertex(x, y + 1)] = vertex(x, y), starts.push_back(vertex(x, y + 1));
    }
  }
  std::vector<std::vector<map::Point>> rings;
  for (std::int64_t s : starts) {
    if (next[s] < 0) continue;
    std::vector<map::Point> pts;
    std::int64_t v = s;
    do {
      pts.emplace_back(static_cast<double>(v % W), static_cast<double>(v / W));
      const std::int64_t n = next[v];
      next[v] = -1;
      v = n;
    } while (v != s && v >= 0);
    // Keep the corners only.
    std::vector<map::Point> corners;
    const std::size_t n = pts.size();
    for (std::size_t k = 0; k < n; ++k) {
      const map::Point& p = pts[(k + n - 1) % n];
      const map::Point& q = pts[k];
      const map::Point& r = pts[(k + 1) % n];
      const double cross = (q.x() - p.x()) * (r.y() - q.y()) - (q.y() - p.y()) * (r.x() - q.x());
      if (cross != 0) corners.push_back(q);
    }
    rings.push_back(std::move(corners));
  }
  return rings;
}

double signed_area(const std::vector<map::Point>& ring) {
  double a = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const map::Point& p = ring[k];
    const map::Point& q = ring[(k + 1) % ring.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

std::vector<map::Point> simplify_ring(const std::vector<map::Point>& ring, double tolerance) {
  if (ring.size() <= 3 || tolerance <= 0) return ring;
  // Split at the point farthest from the first, so that both chains are open.
  std::size_t far = 0;
  double best = -1;
  for (std::size_t k = 1; k < ring.size(); ++k) {
    const double d = std::hypot(ring[k].x() - ring[0].x(), ring[k].y() - ring[0].y());
    if (d > best) best = d, far = k;
  }
  std::vector<map::Point> out = {ring[0]};
  simplify_chain(ring, 0, far, tolerance, out);
  out.push_back(ring[far]);
  simplify_chain(ring, far, 0, tolerance, out);
  return out.size() >= 3 ? out : ring;
}

}  // namespace snav::building
