// Global map figures for BENCHMARKS.md: load + reconstruct per bundled scene, SDF build time
// and memory against resolution, and the cost of one point query.
// Run: build/bench/snav_bench_map --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "snav/map/global_map.h"
#include "snav/sgraph/scene_loader.h"

namespace {

using namespace snav;

struct SceneFile {
  const char* name;
  const char* scene;
  const char* doorways;
};

const SceneFile kScenes[] = {
    {"snav_paper", "scenes/snav_paper.yaml", ""},
    {"sgraphs_realistic", "scenes/sgraphs_realistic/rooms_echo.yaml",
     "scenes/sgraphs_realistic/doorways.yaml"},
    {"apartment_graph", "scenes/graph/apartment_graph.yaml", ""},
    {"large_building", "scenes/large_building.yaml", ""},
};

std::string path(const char* rel) {
  return *rel ? std::string(SNAV_BENCH_SOURCE_DIR) + "/" + rel : std::string();
}

void BM_LoadAndReconstruct(benchmark::State& state) {
  const SceneFile& s = kScenes[state.range(0)];
  state.SetLabel(s.name);
  for (auto _ : state) {
    sgraph::LoadedScene loaded = sgraph::load_scene(path(s.scene), path(s.doorways));
    map::GlobalMap m = map::GlobalMap::build(loaded.scene);
    benchmark::DoNotOptimize(m.free_area());
  }
}
BENCHMARK(BM_LoadAndReconstruct)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_SdfBuildLarge(benchmark::State& state) {
  const double res = state.range(0) / 100.0;
  const sgraph::Scene scene = sgraph::load_scene(path("scenes/large_building.yaml")).scene;
  map::MapSettings coarse;
  coarse.sdf_resolution = 0.5;
  const map::GlobalMap m = map::GlobalMap::build(scene, coarse);
  map::Box grid = m.bounds();
  std::size_t bytes = 0, cells = 0;
  for (auto _ : state) {
    map::SignedDistanceField f = map::SignedDistanceField::build(m.free_space(), grid, res);
    bytes = f.memory_bytes();
    cells = f.width() * f.height();
    benchmark::DoNotOptimize(f.cell(0, 0));
  }
  state.counters["field_MiB"] = bytes / 1048576.0;
  state.counters["cells"] = static_cast<double>(cells);
  state.SetLabel("large_building, " + std::to_string(state.range(0)) + " cm");
}
BENCHMARK(BM_SdfBuildLarge)->Arg(5)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond);

// Random query points in the paper map's bounding box, the same for every query benchmark.
struct PaperQueries {
  map::GlobalMap map;
  std::vector<map::Point> pts;
  PaperQueries() {
    map = map::GlobalMap::build(sgraph::load_scene(path("scenes/snav_paper.yaml")).scene);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> ux(0, 17), uy(0, 15);
    for (int k = 0; k < 4096; ++k) pts.emplace_back(ux(rng), uy(rng));
  }
};
const PaperQueries& paper() {
  static const PaperQueries q;
  return q;
}

template <typename F>
void run_queries(benchmark::State& state, F f) {
  const auto& q = paper();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(q.map, q.pts[k & 4095]));
    ++k;
  }
}

void BM_QueryWallDistanceExact(benchmark::State& state) {
  run_queries(state,
              [](const map::GlobalMap& m, const map::Point& p) { return m.wall_distance(p); });
}
void BM_QuerySdf(benchmark::State& state) {
  run_queries(state, [](const map::GlobalMap& m, const map::Point& p) {
    return m.sdf().distance(p.x(), p.y());
  });
}
void BM_QueryRoomAt(benchmark::State& state) {
  run_queries(state, [](const map::GlobalMap& m, const map::Point& p) {
    return m.room_at(p).value_or(-1);
  });
}
void BM_QueryDiscFits(benchmark::State& state) {
  run_queries(state,
              [](const map::GlobalMap& m, const map::Point& p) { return m.disc_fits(p, 0.2); });
}
BENCHMARK(BM_QueryWallDistanceExact);
BENCHMARK(BM_QuerySdf);
BENCHMARK(BM_QueryRoomAt);
BENCHMARK(BM_QueryDiscFits);

}  // namespace

BENCHMARK_MAIN();
