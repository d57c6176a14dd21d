#include "snav/geometric/path_shortener.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include <chrono>
#include <cmath>

#include "geometric/space_setup.h"
#include "geometric/validity_checkers.h"

namespace snav::geometric {

namespace {
class SeededSimplifier : public ompl::geometric::PathSimplifier {
 public:
  SeededSimplifier(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed)
      : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};
}  // namespace

std::vector<map::Point> shorten_path(const map::GlobalMap& map, const std::vector<map::Point>& path,
                                     const SpaceSpec& space, const ShortenSettings& settings) {
  const int rounds = settings.rounds;
  const TightenSettings* tighten = settings.tighten;
  const Deadline& deadline = settings.deadline;
  const std::uint32_t seed = space.seed;
  if (path.size() < 3 || (rounds <= 0 && !tighten)) return path;
  SpaceSetup setup = make_space(map, space);
  ompl::geometric::PathGeometric p(setup.si);
  ompl::base::ScopedState<> s(setup.si->getStateSpace());
  for (const map::Point& q : path) {
    s[0] = q.x();
    s[1] = q.y();
    p.append(s.get());
  }
  SeededSimplifier simplifier(setup.si, seed);
  for (int k = 0; k < rounds; ++k) {
    if (deadline && std::chrono::steady_clock::now() >= *deadline) break;
    const bool a = simplifier.reduceVertices(p);
    const bool b = simplifier.shortcutPath(p);
    if (!a && !b) break;
  }
  std::vector<map::Point> out;
  for (std::size_t k = 0; k < p.getStateCount(); ++k) out.push_back(to_point(p.getState(k)));
  if (tighten) {
    // The planner's own motion test, on two states allocated once.
    ompl::base::ScopedState<> a(setup.si->getStateSpace()), b(setup.si->getStateSpace());
    const SegmentTest clear = [&](const map::Point& u, const map::Point& w) {
      a[0] = u.x();
      a[1] = u.y();
      b[0] = w.x();
      b[1] = w.y();
      return setup.si->checkMotion(a.get(), b.get());
    };
    out = tighten_path(out, clear, *tighten, deadline);
  }
  return path_length(out) <= path_length(path) ? out : path;
}

bool path_is_valid(const map::GlobalMap& map, const std::vector<map::Point>& path, double radius,
                   double step) {
  if (path.empty()) return false;
  if (!map.disc_fits(path.front(), radius)) return false;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const map::Point &a = path[k - 1], &b = path[k];
    const double len = std::hypot(b.x() - a.x(), b.y() - a.y());
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int i = 1; i <= n; ++i) {
      const double t = double(i) / n;
      if (!map.disc_fits(map::Point(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())),
                         radius))
        return false;
    }
  }
  return true;
}

}  // namespace snav::geometric
