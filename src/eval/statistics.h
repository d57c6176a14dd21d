// Order statistics for benchmark summaries.
#pragma once

#include <vector>

namespace snav::eval {

/// Linear-interpolated quantile q in [0, 1] of `v` (copied and sorted); NaN when empty.
double quantile(std::vector<double> v, double q);

struct BoxStats {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0, lo_whisker = 0, hi_whisker = 0;
  std::size_t n = 0;
};
/// Quartiles and Tukey whiskers (the furthest data within 1.5 IQR of the box).
BoxStats box_stats(const std::vector<double>& v);

}  // namespace snav::eval
