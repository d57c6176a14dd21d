// Planner figures for BENCHMARKS.md: the cost of one validity check (SDF against room
// contours), of one motion check, and of a semantic search on the large building.
// Run: build/bench/snav_bench_planner --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <random>

#include "geometric/space_setup.h"
#include "snav/geometric/exact_optimum.h"
#include "geometric/visibility_graph.h"
#include "snav/semantic/semantic_graph.h"
#include "snav/sgraph/scene_loader.h"

namespace {

using namespace snav;

const map::GlobalMap& load(const char* rel) {
  static std::map<std::string, map::GlobalMap> maps;
  auto it = maps.find(rel);
  if (it == maps.end())
    it = maps.emplace(rel,
                      map::GlobalMap::build(
                          sgraph::load_scene(std::string(SNAV_BENCH_SOURCE_DIR) + "/" + rel).scene))
             .first;
  return it->second;
}

// The paper map's route kitchen -> corridor -> meeting -> lounge as F_R, and random states
// over its bounding box (valid and invalid alike).
struct Checks {
  const map::GlobalMap& m = load("scenes/snav_paper.yaml");
  geometric::PlanningRegion f_r =
      geometric::PlanningRegion::from_map(m, {1, 4, 7, 8}, {102, 106, 109}, 0.3);
  geometric::PlanningRegion box = geometric::PlanningRegion::from_box(m.bounds());
  geometric::SpaceSetup contour =
      geometric::make_space(m, {&f_r, geometric::Validity::Region, 0.2, 0.02, 1});
  geometric::SpaceSetup sdf =
      geometric::make_space(m, {&box, geometric::Validity::Sdf, 0.2, 0.02, 1});
  std::vector<ompl::base::State*> states;
  Checks() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(0, 17), uy(0, 15);
    for (int k = 0; k < 4096; ++k) {
      ompl::base::State* s = contour.si->allocState();
      auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
      v->values[0] = ux(rng);
      v->values[1] = uy(rng);
      states.push_back(s);
    }
  }
};
Checks& checks() {
  static Checks c;
  return c;
}

void BM_StateCheckSdf(benchmark::State& st) {
  Checks& c = checks();
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(c.sdf.si->isValid(c.states[k++ & 4095]));
}
void BM_StateCheckContour(benchmark::State& st) {
  Checks& c = checks();
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(c.contour.si->isValid(c.states[k++ & 4095]));
}
// Motions between consecutive random states, clipped to 1 m (about RRT*'s steering range
// on this map is larger; 1 m keeps most motions valid enough to be checked to the end).
template <bool kContour>
void motion(benchmark::State& st) {
  Checks& c = checks();
  const auto& si = kContour ? c.contour.si : c.sdf.si;
  ompl::base::State* b = si->allocState();
  std::size_t k = 0;
  for (auto _ : st) {
    const ompl::base::State* a = c.states[k & 4095];
    si->getStateSpace()->interpolate(a, c.states[(k + 1) & 4095], 0.1, b);
    benchmark::DoNotOptimize(si->checkMotion(a, b));
    ++k;
  }
  si->freeState(b);
}
void BM_MotionCheckSdf(benchmark::State& st) { motion<false>(st); }
void BM_MotionCheckContour(benchmark::State& st) { motion<true>(st); }
BENCHMARK(BM_StateCheckSdf);
BENCHMARK(BM_StateCheckContour);
BENCHMARK(BM_MotionCheckSdf);
BENCHMARK(BM_MotionCheckContour);

// A* between the far ends of the two wings of the large building (43 rooms, 56 doorways).
void BM_SemanticSearchLarge(benchmark::State& st) {
  const map::GlobalMap& m = load("scenes/large_building.yaml");
  semantic::SemanticSettings s;
  s.edge_cost = static_cast<semantic::EdgeCost>(st.range(0));
  const semantic::SemanticGraph g(m, s);
  const map::RoomContour& a = m.rooms().front();  // corridor_a's first room
  const map::RoomContour& b = m.rooms()[m.rooms().size() - 2];
  for (auto _ : st) benchmark::DoNotOptimize(g.search(a.id, a.center, b.id, b.center).cost);
  st.SetLabel(semantic::to_string(s.edge_cost));
}
BENCHMARK(BM_SemanticSearchLarge)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The exact optimum: its mesh (shrink, triangulate, merge) and one query across the map,
// against the visibility graph that checks it in the tests (built over every vertex pair).
void BM_OptimumMeshPaper(benchmark::State& st) {
  const map::GlobalMap& m = load("scenes/snav_paper.yaml");
  for (auto _ : st) {
    geometric::ExactOptimum opt(m.free_space(), 0.2);
    benchmark::DoNotOptimize(opt.mesh().cells().size());
  }
}
BENCHMARK(BM_OptimumMeshPaper)->Unit(benchmark::kMillisecond);

void BM_OptimumQueryPaper(benchmark::State& st) {
  const map::GlobalMap& m = load("scenes/snav_paper.yaml");
  const geometric::ExactOptimum opt(m.free_space(), 0.2);
  const map::Point a = m.room(1)->center, b = m.room(8)->center;  // kitchen to lounge
  for (auto _ : st) benchmark::DoNotOptimize(opt.shortest(a, b));
}
BENCHMARK(BM_OptimumQueryPaper)->Unit(benchmark::kMicrosecond);

void BM_OptimumVisibilityGraphPaper(benchmark::State& st) {
  const map::GlobalMap& m = load("scenes/snav_paper.yaml");
  for (auto _ : st) {
    geometric::VisibilityGraph vg(m.free_space(), 0.2);
    benchmark::DoNotOptimize(vg.vertex_count());
  }
}
BENCHMARK(BM_OptimumVisibilityGraphPaper)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
