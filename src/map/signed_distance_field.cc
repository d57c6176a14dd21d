#include "snav/map/signed_distance_field.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace snav::map {

void distance_transform_1d(std::vector<double>& f, std::vector<double>& z, std::vector<int>& v,
                           std::vector<double>& d) {
  const int n = static_cast<int>(f.size());
  // Every entry read below is written first: resize, no fill (this runs per row and column).
  v.resize(n);
  z.resize(n + 1);
  d.resize(n);
  constexpr double kInf = 1e20;
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + q * double(q)) - (f[v[k]] + v[k] * double(v[k]))) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + q * double(q)) - (f[v[k]] + v[k] * double(v[k]))) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * double(q - v[k]) + f[v[k]];
  }
}

namespace {

// Squared distance (in cells) from every cell to the nearest cell whose `site` is `site_value`.
// Rows first, then columns in strips of kStrip, each strip read and written row by row:
// reading one column at a time strides through the whole grid for every value.
// `grid` is reused between calls (its pages are already mapped). Floats hold squared cell
// distances exactly up to 2^24 (4096 cells); farther values only lose digits no query needs.
void squared_edt(const std::vector<char>& site, bool site_value, std::size_t nx, std::size_t ny,
                 std::vector<float>& grid) {
  constexpr float kFar = 1e18f;
  constexpr std::size_t kStrip = 16;
  grid.resize(nx * ny);
  for (std::size_t k = 0; k < grid.size(); ++k) grid[k] = (site[k] != 0) == site_value ? 0.0 : kFar;
  std::vector<double> f(nx), z, out;
  std::vector<int> v;
  for (std::size_t j = 0; j < ny; ++j) {                                       // rows
    std::copy(grid.begin() + j * nx, grid.begin() + (j + 1) * nx, f.begin());  // to double
    distance_transform_1d(f, z, v, out);
    std::copy(out.begin(), out.end(), grid.begin() + j * nx);
  }
  std::vector<std::vector<double>> strip(kStrip, std::vector<double>(ny));
  for (std::size_t i0 = 0; i0 < nx; i0 += kStrip) {  // columns, kStrip at a time
    const std::size_t w = std::min(kStrip, nx - i0);
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t c = 0; c < w; ++c) strip[c][j] = grid[j * nx + i0 + c];
    for (std::size_t c = 0; c < w; ++c) {
      distance_transform_1d(strip[c], z, v, out);
      strip[c].swap(out);
    }
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t c = 0; c < w; ++c) grid[j * nx + i0 + c] = strip[c][j];
  }
}

// Even-odd scanline fill of every ring of the free space at cell centres. Each edge hands its
// crossings to the rows it spans, so the work is the edges' length in cells, not rows x edges.
std::vector<char> rasterise(const MultiPolygon& free, double x0, double y0, double res,
                            std::size_t nx, std::size_t ny) {
  std::vector<std::vector<double>> crossings(ny);
  for (const Segment& s : boundary_segments(free)) {
    const Point &a = s.first, &b = s.second;
    const double lo = std::min(a.y(), b.y()), hi = std::max(a.y(), b.y());
    // Rows whose y lies in [lo, hi): half-open, so a vertex on a scanline is counted once.
    // One row more on each side for rounding; the test below is the exact one.
    const double j_lo = std::max(0.0, std::ceil((lo - y0) / res) - 1);
    const double j_hi = std::min(static_cast<double>(ny) - 1, std::ceil((hi - y0) / res));
    for (double jd = j_lo; jd <= j_hi; ++jd) {
      const std::size_t j = static_cast<std::size_t>(jd);
      const double y = y0 + static_cast<double>(j) * res;
      if ((a.y() <= y) != (b.y() <= y))
        crossings[j].push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
  }
  std::vector<char> inside(nx * ny, 0);
  for (std::size_t j = 0; j < ny; ++j) {
    std::vector<double>& xs = crossings[j];
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const double lo = std::ceil((xs[k] - x0) / res), hi = std::floor((xs[k + 1] - x0) / res);
      const long i0 = std::max(0L, static_cast<long>(lo));
      const long i1 = std::min(static_cast<long>(nx) - 1, static_cast<long>(hi));
      for (long i = i0; i <= i1; ++i) inside[j * nx + i] = 1;
    }
  }
  return inside;
}

}  // namespace

SignedDistanceField SignedDistanceField::build(const MultiPolygon& free, const Box& bounds,
                                               double resolution) {
  if (!(resolution > 0)) throw std::invalid_argument("SDF resolution must be positive");
  SignedDistanceField f;
  f.res_ = resolution;
  f.x0_ = bounds.min_corner().x() + 0.5 * resolution;
  f.y0_ = bounds.min_corner().y() + 0.5 * resolution;
  f.nx_ = static_cast<std::size_t>(
      std::ceil((bounds.max_corner().x() - bounds.min_corner().x()) / resolution));
  f.ny_ = static_cast<std::size_t>(
      std::ceil((bounds.max_corner().y() - bounds.min_corner().y()) / resolution));
  f.nx_ = std::max<std::size_t>(f.nx_, 2);
  f.ny_ = std::max<std::size_t>(f.ny_, 2);
  // Refused before anything is allocated: a map of kilometres at centimetres would take
  // gigabytes (found while fuzzing; mostly a scene in the wrong units).
  if (static_cast<double>(f.nx_) * static_cast<double>(f.ny_) > kMaxCells) {
    std::ostringstream m;
    m << "the SDF would need " << f.nx_ << " x " << f.ny_ << " cells at " << resolution
      << " m (more than " << kMaxCells << "): the map spans "
      << bounds.max_corner().x() - bounds.min_corner().x() << " m x "
      << bounds.max_corner().y() - bounds.min_corner().y()
      << " m (fix: check the scene's units, or a coarser --sdf-resolution)";
    throw std::invalid_argument(m.str());
  }
  const std::vector<char> inside = rasterise(free, f.x0_, f.y0_, resolution, f.nx_, f.ny_);
  f.data_.resize(inside.size());
  // The wall lies between a cell centre and its nearest opposite-side centre: half a cell
  // short of the centre-to-centre distance, on average. Both transforms share one grid.
  std::vector<float> sq;
  squared_edt(inside, false, f.nx_, f.ny_, sq);  // to the nearest outside cell
  for (std::size_t k = 0; k < inside.size(); ++k)
    if (inside[k]) f.data_[k] = static_cast<float>((std::sqrt(double(sq[k])) - 0.5) * resolution);
  squared_edt(inside, true, f.nx_, f.ny_, sq);  // to the nearest inside cell
  for (std::size_t k = 0; k < inside.size(); ++k)
    if (!inside[k]) f.data_[k] = static_cast<float>(-(std::sqrt(double(sq[k])) - 0.5) * resolution);
  return f;
}

double SignedDistanceField::distance(double x, double y) const {
  const double gx = (x - x0_) / res_, gy = (y - y0_) / res_;
  const double cx = std::clamp(gx, 0.0, double(nx_ - 1)), cy = std::clamp(gy, 0.0, double(ny_ - 1));
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(cx), nx_ - 2);
  const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(cy), ny_ - 2);
  const double fx = cx - i, fy = cy - j;
  const double v = (1 - fx) * (1 - fy) * cell(i, j) + fx * (1 - fy) * cell(i + 1, j) +
                   (1 - fx) * fy * cell(i, j + 1) + fx * fy * cell(i + 1, j + 1);
  const double outside = std::hypot(gx - cx, gy - cy) * res_;
  return v - outside;
}

}  // namespace snav::map
