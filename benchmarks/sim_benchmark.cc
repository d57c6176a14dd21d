// Simulation figures for BENCHMARKS.md: a headless rollout's cost per simulated second
// against a bare mj_step loop on the same compiled model, and a whole cross-building run.
// Run: build/bench/snav_bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "snav/nav/replanning_navigator.h"
#include "snav/semantic/endpoint.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sim/mujoco_world.h"
#include "snav/sim/rollout.h"
#include "snav/sim/urdf_importer.h"
#include "snav/planner/snav_planner.h"

namespace {

using namespace snav;

struct Setup {
  map::GlobalMap map = map::GlobalMap::build(
      sgraph::load_scene(std::string(SNAV_BENCH_SOURCE_DIR) + "/scenes/snav_paper.yaml").scene);
  sim::RobotModel robot =
      sim::import_urdf(std::string(SNAV_BENCH_SOURCE_DIR) + "/models/diffbot.urdf");
  std::vector<map::Point> path;
  ::snav::planner::Plan plan;
  ::snav::planner::PlannerSettings settings;
  Setup() {
    settings.iterations = 1500;
    settings.robot_radius = robot.footprint_radius + 0.08;
    ::snav::planner::SnavPlanner planner(map, settings);
    plan = planner.plan(semantic::resolve_endpoint("kitchen", map),
                        semantic::resolve_endpoint("lounge", map));
    path = plan.path;
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}

// mj_step alone on the rollout's own scene (the building and the robot; no door moves in it),
// wheels turning.
void BM_BareMjStepPerSimSecond(benchmark::State& st) {
  const Setup& s = setup();
  const std::string xml =
      sim::build_mjcf(s.map, sim::run_scene(sim::RunSettings{}),
                      sim::RobotPlacement{&s.robot, s.path[0].x(), s.path[0].y(), 0});
  std::shared_ptr<const mjModel> model(sim::load_model_from_xml(xml).release(),
                                       sim::ModelDeleter());
  sim::MujocoWorld world(model);
  const int steps = static_cast<int>(std::lround(1.0 / model->opt.timestep));
  for (auto _ : st) {
    mjData* d = world.data();
    mj_resetData(model.get(), d);
    d->ctrl[0] = 4.0;
    d->ctrl[1] = 6.0;  // a gentle circle inside the kitchen
    for (int k = 0; k < steps; ++k) mj_step(model.get(), d);
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  st.counters["sim_s"] = 1.0;
}
BENCHMARK(BM_BareMjStepPerSimSecond)->Unit(benchmark::kMillisecond);

// Records the controls the rollout applied, after each control step.
class ControlRecorder : public sim::RunObserver {
 public:
  struct Sample {
    double time;
    std::vector<double> ctrl;
  };
  std::vector<Sample> samples;
  void on_step(const mjModel* m, mjData* d, const sim::RunFrame&) override {
    samples.push_back({d->time, std::vector<double>(d->ctrl, d->ctrl + m->nu)});
  }
  void on_end(const mjModel*, mjData*, const sim::RunFrame&) override {}
};

// mj_step alone replaying the rollout's own controls on the rollout's own compiled scene:
// the same trajectory (to within the replay's timing), contacts and all, without the
// tracker, the contact scan, the clearance and the logging: the baseline of the rollout's
// performance target.
void BM_BareReplayOfTheRolloutPerSimSecond(benchmark::State& st) {
  const Setup& s = setup();
  ControlRecorder rec;
  sim::drive_path(s.map, s.robot, s.path, sim::RunSettings{}, &rec);
  const double yaw0 = std::atan2(s.path[1].y() - s.path[0].y(), s.path[1].x() - s.path[0].x());
  const std::string xml =
      sim::build_mjcf(s.map, sim::run_scene(sim::RunSettings{}),
                      sim::RobotPlacement{&s.robot, s.path[0].x(), s.path[0].y(), yaw0});
  std::shared_ptr<const mjModel> model(sim::load_model_from_xml(xml).release(),
                                       sim::ModelDeleter());
  sim::MujocoWorld world(model);
  double sim_time = 0;
  for (auto _ : st) {
    mjData* d = world.data();
    mj_resetData(model.get(), d);
    mj_forward(model.get(), d);
    const auto t0 = std::chrono::steady_clock::now();
    for (const ControlRecorder::Sample& c : rec.samples) {
      for (int k = 0; k < model->nu && k < static_cast<int>(c.ctrl.size()); ++k)
        d->ctrl[k] = c.ctrl[k];
      while (d->time < c.time - 1e-9) mj_step(model.get(), d);
    }
    sim_time = d->time;
    st.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / sim_time);
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  st.counters["sim_s"] = sim_time;
}
BENCHMARK(BM_BareReplayOfTheRolloutPerSimSecond)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// The harness's rollout across the paper map; time per simulated second of the loop alone
// (the scene's compilation is reported by the whole-run figure).
void BM_RolloutPerSimSecond(benchmark::State& st) {
  const Setup& s = setup();
  double per_sim_second = 0, sim_time = 0;
  for (auto _ : st) {
    const sim::RunResult r = sim::drive_path(s.map, s.robot, s.path, sim::RunSettings{});
    per_sim_second = r.wall_seconds / r.sim_time;
    sim_time = r.sim_time;
    st.SetIterationTime(per_sim_second);
  }
  st.counters["sim_s"] = sim_time;
}
BENCHMARK(BM_RolloutPerSimSecond)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

// The same rollout with the robot's lidar and door watching on (no door closes: the cost of
// perceiving, i.e. the scans while a doorway ahead is in range, and the door rule).
void BM_RolloutWithLidarPerSimSecond(benchmark::State& st) {
  const Setup& s = setup();
  double per_sim_second = 0, sim_time = 0;
  long scans = 0;
  for (auto _ : st) {
    ::snav::planner::SnavPlanner planner(s.map, s.settings);
    nav::ReplanningNavigator navigator(s.map, planner, s.plan, {});
    const sim::RunResult r =
        sim::drive_path(s.map, s.robot, s.path, sim::RunSettings{}, nullptr, &navigator);
    per_sim_second = r.wall_seconds / r.sim_time;
    sim_time = r.sim_time;
    scans = r.scans;
    st.SetIterationTime(per_sim_second);
  }
  st.counters["sim_s"] = sim_time;
  st.counters["scans"] = static_cast<double>(scans);
}
BENCHMARK(BM_RolloutWithLidarPerSimSecond)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// A whole cross-building run: compile the scene, drive to the goal.
void BM_WholeRollout(benchmark::State& st) {
  const Setup& s = setup();
  for (auto _ : st)
    benchmark::DoNotOptimize(sim::drive_path(s.map, s.robot, s.path, sim::RunSettings{}).steps);
}
BENCHMARK(BM_WholeRollout)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
