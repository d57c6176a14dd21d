#include "snav/sim/path_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace snav::sim {

void TrackerSettings::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("tracker setting ") + what);
  };
  need(std::isfinite(max_speed) && max_speed >= 0 && max_speed < 10,
       "max_speed must be in [0, 10) m/s (0: the robot's top speed)");
  need(min_speed >= 0 && (max_speed == 0 || min_speed <= max_speed),
       "min_speed must be in [0, max_speed]");
  need(max_turn_rate > 0, "max_turn_rate must be > 0");
  need(max_accel > 0 && max_turn_accel > 0, "accelerations must be > 0");
  need(lookahead > 0.01, "lookahead must be > 0.01 m");
  need(min_lookahead > 0.01 && min_lookahead <= lookahead,
       "min_lookahead must be in (0.01 m, lookahead]");
  need(lookahead_time > 0, "lookahead_time must be > 0 s");
  need(min_turn_radius >= 0 && approach_distance >= 0, "radii and distances must be >= 0");
  need(goal_tolerance > 0, "goal_tolerance must be > 0");
  need(std::isfinite(search_distance) && search_distance >= lookahead,
       "search_distance must be finite and >= lookahead");
  need(cusp_angle > M_PI / 2 && cusp_angle <= M_PI, "cusp_angle must be in (pi/2, pi]");
  need(rotate_in_place > 0 && rotate_in_place <= M_PI, "rotate_in_place must be in (0, pi]");
  need(std::isfinite(corner_cut) && corner_cut > 0, "corner_cut must be > 0 m");
  need(min_corner_lookahead > 0.01 && min_corner_lookahead <= min_lookahead,
       "min_corner_lookahead must be in (0.01 m, min_lookahead]");
  need(std::isfinite(slow_distance) && slow_distance >= 0, "slow_distance must be >= 0 m");
  need(slow_fraction > 0 && slow_fraction <= 1, "slow_fraction must be in (0, 1]");
}

PathTracker::PathTracker(std::vector<map::Point> path, const TrackerSettings& s)
    : path_(std::move(path)), s_(s) {
  s_.validate();
  if (s_.max_speed <= 0)
    throw std::invalid_argument("path tracker: max_speed must be > 0 (fit_tracker sets it)");
  if (path_.size() < 2)
    throw std::invalid_argument("path tracker: the path needs two points or more");
}

void PathTracker::replace_path(std::vector<map::Point> path) {
  if (path.size() < 2) throw std::invalid_argument("PathTracker: a path needs two points or more");
  path_ = std::move(path);
  place_ = {};
  brake_first_ = true;
}

std::pair<double, double> PathTracker::bend_limits(const map::Point& here, double ahead,
                                                   double span) const {
  map::Point from = here;
  std::size_t seg = place_.seg;
  if (ahead > 0) {
    from = lookahead_point(path_, here, place_.seg, ahead);
    seg = nearest_place(path_, from, place_, ahead + s_.search_distance).seg;
  }
  const double bend = corner_lookahead(path_bend_radius(path_, from, seg, span), s_.corner_cut);
  if (bend >= s_.lookahead) return {s_.lookahead, s_.max_speed};  // no bend to slow for
  const double lookahead = std::max(bend, s_.min_corner_lookahead);
  // Speed and lookahead go together (Nav2's velocity-scaled lookahead): a short lookahead
  // at speed steers late and overshoots.
  const double v = std::max(s_.min_speed, lookahead / s_.lookahead_time);
  return {lookahead, v};
}

void PathTracker::realign(const Pose2& pose) {
  // From the segment before the last: a path folding back on itself (a U-turn round a jamb)
  // must not be taken up on its later leg.
  const PathPlace back{place_.seg > 0 ? place_.seg - 1 : 0, 0};
  place_ = nearest_place(
      path_, map::Point(pose.x, pose.y), back,
      remaining_length(path_, back) - remaining_length(path_, place_) + s_.search_distance);
  v_ = w_ = 0;
  brake_first_ = false;
  align_first_ = true;
}

VelocityCommand PathTracker::update(const Pose2& pose, double dt, double clearance) {
  const map::Point here(pose.x, pose.y);
  VelocityCommand cmd;
  const double to_goal = boost::geometry::distance(here, path_.back());
  // Near the goal point is not enough: a path that passes its own end on the way (out and
  // back) is driven to its end.
  if (to_goal < s_.goal_tolerance &&
      remaining_length(path_, nearest_place(path_, here, place_, s_.search_distance)) <
          2 * s_.goal_tolerance) {
    v_ = rate_limit(v_, 0, s_.max_accel, dt);
    w_ = rate_limit(w_, 0, s_.max_turn_accel, dt);
    cmd.v = v_;
    cmd.w = w_;
    cmd.at_goal = true;
    return cmd;
  }
  if (brake_first_) {
    // A new path may point anywhere, backwards too: turning while still rolling sweeps an
    // arc into whatever is beside the robot. Stop straight along the old path first (it was
    // clear ahead), then take up the new one.
    v_ = rate_limit(v_, 0, s_.max_accel, dt);
    w_ = rate_limit(w_, 0, s_.max_turn_accel, dt);
    if (std::abs(v_) > 0.01 || std::abs(w_) > 0.05) {
      cmd.v = v_;
      cmd.w = w_;
      return cmd;
    }
    brake_first_ = false;
    align_first_ = true;
    // Braking carried the robot past the new path's start: go back to it along the way it
    // came (clear: it was just driven) rather than cutting across to the path.
    if (boost::geometry::distance(here, path_.front()) > 0.02) {
      path_.insert(path_.begin(), here);
      place_ = {};
    }
  }
  // The segment the robot is on: its progress along the path only moves forward. The
  // lookahead starts from the robot's projection on that segment.
  // A cusp is passed only by reaching it, never by a stretch beyond it that lies near.
  place_ =
      nearest_place(path_, here, place_,
                    std::min(s_.search_distance, distance_to_cusp(path_, place_, s_.cusp_angle)));
  // A cusp reached: the robot goes on from the segment after it (it turns there first).
  std::size_t cusp = 0;
  double to_cusp = distance_to_cusp(path_, place_, s_.cusp_angle, &cusp);
  if (to_cusp < s_.goal_tolerance) {
    place_ = {cusp, 0.0};
    to_cusp = distance_to_cusp(path_, place_, s_.cusp_angle);
  }
  // Slow (starting, or slowed for a tight turn) means a short lookahead: a long one cuts
  // inside the corner, and the corner of a doorway is its jamb.
  double lookahead = std::clamp(s_.lookahead_time * std::abs(v_), s_.min_lookahead, s_.lookahead);
  // A bend here shortens the lookahead (pure pursuit cuts inside a bend by more the longer
  // it looks ahead); bends further on cap the speed so that the robot can brake for them.
  const auto [bend_lookahead, bend_speed] = bend_limits(here, 0, lookahead);
  lookahead = std::min(lookahead, bend_lookahead);
  double speed_cap = bend_speed;
  for (double ahead : {0.15, 0.3, 0.45, 0.6}) {
    const double v_b = bend_limits(here, ahead, s_.lookahead).second;
    speed_cap = std::min(speed_cap, std::sqrt(v_b * v_b + 2 * s_.max_accel * ahead));
  }
  // Never past a cusp: the robot must reach it before it turns back.
  lookahead = std::min(lookahead, std::max(to_cusp, 0.01));
  const map::Point target = lookahead_point(path_, here, place_.seg, lookahead);
  const double err = heading_error(pose, target);
  double v = 0, w = 0;
  // From rest on a new path, face it squarely before rolling: an arc started 1 rad off the
  // path cuts inside the next corner, and a replan's next corner is often a doorway's jamb.
  if (align_first_ && std::abs(err) < 0.2) align_first_ = false;
  if (std::abs(err) > (align_first_ ? 0.2 : s_.rotate_in_place)) {
    w = std::copysign(s_.max_turn_rate, err);  // turn on the spot first
  } else {
    const double k = pursuit_curvature(pose, target);
    // It stops at a cusp as at the goal.
    v = regulated_speed(std::min(s_.max_speed, speed_cap), k, s_.min_turn_radius,
                        std::min(to_goal, to_cusp), s_.approach_distance, s_.min_speed);
    v = proximity_speed(v, clearance, s_.slow_distance, s_.slow_fraction);
    w = v * k;
    if (std::abs(w) > s_.max_turn_rate) {  // keep the curvature, slow down
      v *= s_.max_turn_rate / std::abs(w);
      w = std::copysign(s_.max_turn_rate, w);
    }
  }
  v_ = rate_limit(v_, v, s_.max_accel, dt);
  w_ = rate_limit(w_, w, s_.max_turn_accel, dt);
  cmd.v = v_;
  cmd.w = w_;
  return cmd;
}

}  // namespace snav::sim
