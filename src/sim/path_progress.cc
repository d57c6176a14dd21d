#include "snav/sim/path_progress.h"

namespace snav::sim {

void PathProgress::start(const std::vector<map::Point>& path) {
  done_before_ = covered();
  path_ = path;
  place_ = {};
  length_ = remaining_length(path_, place_);
  remaining_ = length_;
}

void PathProgress::update(const map::Point& p) {
  if (path_.size() < 2) return;
  // As the tracker does: a cusp (the path doubling back) is passed only by reaching it.
  place_ = nearest_place(path_, p, place_,
                         std::min(window_, distance_to_cusp(path_, place_, kCuspAngle)));
  std::size_t cusp = 0;
  if (distance_to_cusp(path_, place_, kCuspAngle, &cusp) < kCuspReach) place_ = {cusp, 0.0};
  remaining_ = remaining_length(path_, place_);
}

}  // namespace snav::sim
