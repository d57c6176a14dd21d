// Rendering figures for BENCHMARKS.md: frames per second of a bare mjv_updateScene +
// mjr_render + mjr_readPixels loop against the harness's renderer (overlays, text, frame
// assembly; and with PNG + MP4 output) on the same scene, camera and size, headless EGL.
// Run: build/bench/snav_bench_render --benchmark_repetitions=3
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <vector>

#include "snav/sgraph/scene_loader.h"
#include "snav/sim/mjcf_builder.h"
#include "snav/sim/mujoco_world.h"
#include "snav/sim/rollout.h"
#include "snav/sim/urdf_importer.h"
#include "snav/render/egl_context.h"
#include "snav/render/run_renderer.h"

namespace {

using namespace snav;

struct Scene {
  map::GlobalMap map = map::GlobalMap::build(
      sgraph::load_scene(std::string(SNAV_BENCH_SOURCE_DIR) + "/scenes/snav_paper.yaml").scene);
  sim::RobotModel robot =
      sim::import_urdf(std::string(SNAV_BENCH_SOURCE_DIR) + "/models/diffbot.urdf");
  std::shared_ptr<const mjModel> model;
  std::unique_ptr<sim::MujocoWorld> world;
  Scene() {
    model.reset(
        sim::load_model_from_xml(sim::build_mjcf(map, {}, sim::RobotPlacement{&robot, 3, 3, 0}))
            .release(),
        sim::ModelDeleter());
    world = std::make_unique<sim::MujocoWorld>(model);
  }
};
Scene& scene() {
  static Scene s;
  return s;
}

void BM_BareMjrRender(benchmark::State& st) {
  Scene& s = scene();
  const int W = static_cast<int>(st.range(0)), H = static_cast<int>(st.range(1));
  render::EglContext egl;
  mjvScene scn;
  mjrContext con;
  mjvOption opt;
  mjvCamera cam;
  mjv_defaultScene(&scn);
  mjr_defaultContext(&con);
  mjv_defaultOption(&opt);
  cam = render::top_camera(s.model.get(), s.map.bounds(), W, H);  // the harness's view
  mjv_makeScene(s.model.get(), &scn, 8000);
  mjr_makeContext(s.model.get(), &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(W) * H * 3);
  const mjrRect vp = {0, 0, W, H};
  for (auto _ : st) {
    mjv_updateScene(s.model.get(), s.world->data(), &opt, nullptr, &cam, mjCAT_ALL, &scn);
    mjr_render(vp, &scn, &con);
    mjr_readPixels(rgb.data(), nullptr, vp, &con);
    benchmark::DoNotOptimize(rgb[0]);
  }
  st.counters["fps"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.SetLabel(egl.renderer());
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
}
BENCHMARK(BM_BareMjrRender)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_HarnessRenderer(benchmark::State& st) {
  Scene& s = scene();
  render::RenderSettings rs;
  rs.width = static_cast<int>(st.range(0));
  rs.height = static_cast<int>(st.range(1));
  rs.fps = 120;  // a frame at every step below
  render::RenderOverlays ov;
  ov.path = {map::Point(3, 3), map::Point(3, 6.1), map::Point(12, 7.9), map::Point(14, 11),
             map::Point(15.5, 11.5)};
  ov.route_rooms = {1, 4, 7, 8};
  render::RunRenderer r(s.map, ov, rs);
  std::vector<sim::Pose2> trail(600, sim::Pose2{3, 3, 0});
  std::vector<sim::ContactEvent> none;
  double t = 0;
  for (auto _ : st) {
    sim::RunFrame f{t, {3, 3, 0}, 0.4, 0.4, 0.0, "running", &trail, &none};
    t += 1.0 / 120;
    r.on_step(s.model.get(), s.world->data(), f);
  }
  st.counters["fps"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HarnessRenderer)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The whole output path: every frame as PNG and into the MP4, encoded on the renderer's
// encoder thread. "ms_per_frame" includes draining the queue and closing the video at the
// end, so it is the frame rate a run with --render sustains.
void BM_HarnessToPngAndMp4(benchmark::State& st) {
  Scene& s = scene();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("snav_bench_render_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  render::RenderSettings rs;
  rs.width = static_cast<int>(st.range(0));
  rs.height = static_cast<int>(st.range(1));
  rs.fps = 120;
  // range(2): 3 both, 1 PNG frames only, 2 the MP4 only.
  if (st.range(2) & 1) rs.frames_dir = (dir / "frames").string();
  if (st.range(2) & 2) rs.video = (dir / "run.mp4").string();
  render::RenderOverlays ov;
  ov.path = {map::Point(3, 3), map::Point(3, 6.1), map::Point(12, 7.9), map::Point(14, 11),
             map::Point(15.5, 11.5)};
  ov.route_rooms = {1, 4, 7, 8};
  std::vector<sim::Pose2> trail(600, sim::Pose2{3, 3, 0});
  std::vector<sim::ContactEvent> none;
  const auto t0 = std::chrono::steady_clock::now();
  double t = 0;
  {
    render::RunRenderer r(s.map, ov, rs);
    for (auto _ : st) {
      sim::RunFrame f{t, {3, 3, 0}, 0.4, 0.4, 0.0, "running", &trail, &none};
      t += 1.0 / 120;
      r.on_step(s.model.get(), s.world->data(), f);
    }
    sim::RunFrame f{t, {3, 3, 0}, 0.4, 0.4, 0.0, "done", &trail, &none};
    r.on_end(s.model.get(), s.world->data(), f);  // drains the encoder, closes the MP4
  }
  const double ms = 1e3 *
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                    static_cast<double>(st.iterations());
  st.counters["ms_per_frame"] = ms;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_HarnessToPngAndMp4)
    ->Args({640, 480, 3})
    ->Args({640, 480, 1})
    ->Args({640, 480, 2})
    ->Args({1280, 720, 3})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
