// A 2D signed distance field on a regular grid: positive in free space, negative outside,
// zero on the walls. Built by rasterising the free space (scanline, even-odd) and running an
// exact Euclidean distance transform (Felzenszwalb & Huttenlocher) inside and outside.
#pragma once

#include <cstddef>
#include <vector>

#include "snav/map/geometry.h"

namespace snav::map {

class SignedDistanceField {
 public:
  SignedDistanceField() = default;

  /// Most cells a field may have (about 700 MB while it is built).
  static constexpr double kMaxCells = 5e7;

  /// Builds the field over `bounds` with square cells of `resolution` metres.
  /// Error against the exact distance is below one cell. Throws std::invalid_argument
  /// when it would need more than kMaxCells.
  static SignedDistanceField build(const MultiPolygon& free_space, const Box& bounds,
                                   double resolution);

  /// Bilinear interpolation of the field at (x, y); outside the grid, the nearest border
  /// value minus the distance to the grid (still a lower bound, negative).
  double distance(double x, double y) const;
  /// Value at cell (i, j) (column i, row j).
  float cell(std::size_t i, std::size_t j) const { return data_[j * nx_ + i]; }

  std::size_t width() const { return nx_; }
  std::size_t height() const { return ny_; }
  double resolution() const { return res_; }
  Point origin() const { return Point(x0_, y0_); }  // centre of cell (0, 0)
  std::size_t memory_bytes() const { return data_.capacity() * sizeof(float); }

 private:
  double x0_ = 0, y0_ = 0, res_ = 1;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<float> data_;
};

/// 1D squared Euclidean distance transform of `f` (Felzenszwalb & Huttenlocher 2012), in
/// place; `f` holds 0 at sites and a large value elsewhere. Exposed for testing.
void distance_transform_1d(std::vector<double>& f, std::vector<double>& scratch_z,
                           std::vector<int>& scratch_v, std::vector<double>& out);

}  // namespace snav::map
