// A headless render of a bundled scene: frames are not blank, the robot and the walls show
// where the cameras must see them, the MP4 is valid, and rendering never changes the run.
#include "snav/render/run_renderer.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "snav/sgraph/scene_loader.h"
#include "snav/sim/rollout.h"
#include "snav/sim/urdf_importer.h"
#include "snav/render/egl_context.h"
#include "test_support.h"

namespace snav::render {
namespace {

// False only where no EGL platform exists (EglUnavailable) and the set-up does not promise
// one; any other failure of the render path propagates and fails the test.
bool egl_available() {
  try {
    EglContext probe;
    return true;
  } catch (const EglUnavailable& e) {
    if (test::egl_required()) throw;
    return false;
  }
}

struct Fixture {
  map::GlobalMap map = map::GlobalMap::build(
      sgraph::load_scene(test::source_dir() + "/scenes/snav_paper.yaml").scene);
  sim::RobotModel robot = sim::import_urdf(test::source_dir() + "/models/diffbot.urdf");
  std::vector<map::Point> path = {map::Point(1.0, 3.0), map::Point(4.0, 3.0)};
};

bool is_robot_blue(const unsigned char* p) { return p[2] > 120 && p[0] < 90 && p[2] > p[1] + 40; }
bool is_marker(const unsigned char* p) { return p[0] < 40 && p[1] > 200 && p[2] > 170 && p[2] < 230; }
bool is_wall_grey(const unsigned char* p) {
  return std::abs(p[0] - p[1]) < 18 && std::abs(p[1] - p[2]) < 25 && p[0] > 60 && p[0] < 200;
}

struct PixelCount {
  long n = 0;
  double cx = 0, cy = 0;
};
template <typename Pred>
PixelCount count(const std::vector<unsigned char>& rgb, int w, int h, Pred pred) {
  PixelCount c;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (pred(&rgb[(static_cast<std::size_t>(y) * w + x) * 3])) {
        ++c.n;
        c.cx += x;
        c.cy += y;
      }
  if (c.n) c.cx /= c.n, c.cy /= c.n;
  return c;
}

std::string run_command(const std::string& cmd) {
  std::array<char, 512> buf{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  while (p && fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  return out;
}

TEST(RunRenderer, TopAndFollowFramesVideoAndSummary) {
  if (!egl_available()) GTEST_SKIP() << "no usable EGL here";
  Fixture f;
  const std::filesystem::path dir = test::temp_dir() / "render";
  RenderSettings s;
  s.frames_dir = (dir / "frames").string();
  s.png_every = 5;
  s.video = (dir / "run.mp4").string();
  s.summary = (dir / "summary.png").string();
  s.camera = CameraMode::Both;
  s.width = 320;
  s.height = 240;
  s.fps = 10;
  RenderOverlays ov;
  ov.path = f.path;
  ov.route_rooms = {1};
  RunRenderer renderer(f.map, ov, s);
  const sim::RunResult with =
      sim::drive_path(f.map, f.robot, f.path, sim::RunSettings{}, &renderer);
  ASSERT_EQ(with.status, sim::RunStatus::Success);
  ASSERT_GT(renderer.frames(), 20);

  // Rendering never changes the simulation.
  const sim::RunResult without = sim::drive_path(f.map, f.robot, f.path, sim::RunSettings{});
  EXPECT_EQ(with.steps, without.steps);
  EXPECT_DOUBLE_EQ(with.driven_length, without.driven_length);
  EXPECT_DOUBLE_EQ(with.trajectory.back().x, without.trajectory.back().x);

  // The last frame: top view on the left half, follow view on the right.
  const std::vector<unsigned char>& img = renderer.last_frame();
  const int W = renderer.frame_width(), H = renderer.frame_height();
  ASSERT_EQ(W, 640);
  std::vector<unsigned char> left(static_cast<std::size_t>(320) * H * 3), right(left.size());
  for (int y = 0; y < H; ++y) {
    std::copy_n(&img[(static_cast<std::size_t>(y) * W) * 3], 320 * 3,
                &left[static_cast<std::size_t>(y) * 320 * 3]);
    std::copy_n(&img[(static_cast<std::size_t>(y) * W + 320) * 3], 320 * 3,
                &right[static_cast<std::size_t>(y) * 320 * 3]);
  }
  const PixelCount walls = count(left, 320, H, is_wall_grey);
  EXPECT_GT(walls.n, 500) << "the top view shows the building's walls";
  const PixelCount robot_follow = count(right, 320, H, is_robot_blue);
  ASSERT_GT(robot_follow.n, 50) << "the follow camera sees the robot";
  EXPECT_NEAR(robot_follow.cx, 160, 60);
  EXPECT_NEAR(robot_follow.cy, H / 2.0, 70);
  // The robot ends near (4, 3): in the top view, left of centre (x < 8.5) and low (y < 7.5).
  const PixelCount robot_top = count(left, 320, H, is_robot_blue);
  ASSERT_GT(robot_top.n, 0);
  EXPECT_LT(robot_top.cx, 160);
  EXPECT_GT(robot_top.cy, H / 2.0);
  // Over the path's blue, the robot's own marker: at the path's far end (x = 4 of 1..4),
  // so right of the blue's centre, and in a colour nothing else in the frame has.
  const PixelCount marker = count(left, 320, H, is_marker);
  ASSERT_GT(marker.n, 15) << "the top view draws the robot on top";
  EXPECT_GT(marker.cx, robot_top.cx);
  EXPECT_NEAR(marker.cy, robot_top.cy, 10);
  EXPECT_EQ(count(right, 320, H, is_marker).n, 0) << "the follow view shows the robot itself";

  EXPECT_TRUE(std::filesystem::exists(s.summary));
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000000.png"));
  // ffprobe: H.264, yuv420p, the size and every frame.
  const std::string probe = run_command(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 '" +
      s.video + "' 2>&1");
  EXPECT_EQ(probe, "h264,640,240,yuv420p," + std::to_string(renderer.frames()) + "\n") << probe;
}

}  // namespace
}  // namespace snav::render
