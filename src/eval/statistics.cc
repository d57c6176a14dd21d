#include "eval/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snav::eval {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (pos - i) * (v[j] - v[i]);
}

BoxStats box_stats(const std::vector<double>& v) {
  BoxStats b;
  b.n = v.size();
  if (v.empty()) return b;
  b.min = *std::min_element(v.begin(), v.end());
  b.max = *std::max_element(v.begin(), v.end());
  b.q1 = quantile(v, 0.25);
  b.median = quantile(v, 0.5);
  b.q3 = quantile(v, 0.75);
  const double iqr = b.q3 - b.q1;
  b.lo_whisker = b.max;
  b.hi_whisker = b.min;
  for (double x : v) {
    if (x >= b.q1 - 1.5 * iqr) b.lo_whisker = std::min(b.lo_whisker, x);
    if (x <= b.q3 + 1.5 * iqr) b.hi_whisker = std::max(b.hi_whisker, x);
  }
  return b;
}

}  // namespace snav::eval
