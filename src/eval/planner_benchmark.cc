#include "snav/eval/planner_benchmark.h"

#include <random>
#include <stdexcept>

#include "snav/geometric/exact_optimum.h"
#include "snav/semantic/endpoint.h"
#include "snav/planner/snav_planner.h"

namespace snav::eval {

void BenchSettings::validate() const {
  if (queries < 1 || queries > 10000000)
    throw std::invalid_argument("bench: --queries must be in [1, 1e7]");
  if (modes.empty()) throw std::invalid_argument("bench: give at least one mode");
  if (!(min_clearance >= 0)) throw std::invalid_argument("bench: min_clearance must be >= 0");
  planner.validate();
}

std::vector<RandomPair> random_pairs(const map::GlobalMap& map, int count, std::uint32_t seed,
                                     double need) {
  if (map.rooms().size() < 2) throw std::invalid_argument("the map needs two rooms or more");
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, map.rooms().size() - 1);
  auto point_in = [&](const map::RoomContour& r) {
    std::uniform_real_distribution<double> ux(r.box.min_corner().x(), r.box.max_corner().x());
    std::uniform_real_distribution<double> uy(r.box.min_corner().y(), r.box.max_corner().y());
    for (int k = 0; k < 10000; ++k) {
      // y first, in sequence: the pairs GCC drew before, now from every compiler.
      const double y = uy(rng);
      const double x = ux(rng);
      const map::Point p(x, y);
      if (boost::geometry::covered_by(p, r.polygon) && map.wall_distance(p) >= need) return p;
    }
    throw std::invalid_argument("room " + std::to_string(r.id) + " has no point with clearance " +
                                std::to_string(need) + " m");
  };
  std::vector<RandomPair> out;
  for (int k = 0; k < count; ++k) {
    std::size_t a = pick(rng), b = pick(rng);
    while (b == a) b = pick(rng);
    RandomPair q;
    q.start_room = map.rooms()[a].id;
    q.goal_room = map.rooms()[b].id;
    q.start = point_in(map.rooms()[a]);
    q.goal = point_in(map.rooms()[b]);
    out.push_back(q);
  }
  return out;
}

std::vector<BenchQuery> make_queries(const map::GlobalMap& map, const BenchSettings& s) {
  std::vector<RandomPair> pairs;
  try {
    pairs = random_pairs(map, s.queries, s.seed, s.planner.robot_radius + s.min_clearance);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("bench: ") + e.what());
  }
  const geometric::ExactOptimum exact(map.free_space(), s.planner.robot_radius);
  std::vector<BenchQuery> out;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    BenchQuery q;
    q.index = static_cast<int>(k);
    q.start_room = pairs[k].start_room;
    q.goal_room = pairs[k].goal_room;
    q.start = pairs[k].start;
    q.goal = pairs[k].goal;
    q.optimum = exact.shortest(q.start, q.goal, &q.optimum_path);
    out.push_back(q);
  }
  return out;
}

std::vector<BenchRow> run_benchmark(
    const map::GlobalMap& map, const BenchSettings& s, const std::vector<BenchQuery>& queries,
    const std::function<void(const BenchQuery&, const BenchRow&)>& on_row) {
  s.validate();
  std::vector<BenchRow> rows;
  for (const BenchQuery& q : queries) {
    for (planner::Mode mode : s.modes) {
      planner::PlannerSettings ps = s.planner;
      ps.mode = mode;
      ps.seed = s.planner.seed * 1000003u + static_cast<std::uint32_t>(q.index);
      planner::SnavPlanner planner(map, ps);  // fresh: nothing reused between queries
      semantic::Endpoint from{q.start_room, q.start, ""}, to{q.goal_room, q.goal, ""};
      const planner::Plan p = planner.plan(from, to);
      BenchRow row;
      row.query = q.index;
      row.mode = mode;
      row.status = p.status;
      row.samples = p.samples;
      row.raw_length = p.raw_length;
      row.length = p.length;
      row.seconds = p.total_seconds;
      row.optimum = q.optimum;
      row.route_rooms = p.route.rooms.size();
      if (p.status == planner::PlanStatus::Success) row.path = p.path;
      row.progress = p.progress;
      rows.push_back(row);
      if (on_row) on_row(q, row);
    }
  }
  return rows;
}

}  // namespace snav::eval
