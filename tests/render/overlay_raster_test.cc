#include "render/overlay_raster.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "snav/render/frame_encoder.h"
#include "test_support.h"

namespace snav::render {
namespace {

struct Canvas {
  int w = 64, h = 48;
  std::vector<unsigned char> rgb =
      std::vector<unsigned char>(static_cast<std::size_t>(64) * 48 * 3, 0);
  ImageView view() { return {rgb.data(), w, h, w * 3}; }
  unsigned char red(int x, int y) const { return rgb[(static_cast<std::size_t>(y) * w + x) * 3]; }
  int painted() const {
    int n = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) n += red(x, y) > 0;
    return n;
  }
};

const Rgba kHalfRed{1, 0, 0, 0.5f};

TEST(OverlayRaster, ALineBlendsEachPixelOnce) {
  for (const auto& [a, b] :
       {std::pair{Pixel{2, 3}, Pixel{60, 40}}, std::pair{Pixel{5, 45}, Pixel{9, 1}},
        std::pair{Pixel{1, 20}, Pixel{62, 20}}}) {
    Canvas c;
    ImageView v = c.view();
    draw_line(v, a, b, 3, kHalfRed);
    ASSERT_GT(c.painted(), 0);
    for (int y = 0; y < c.h; ++y)
      for (int x = 0; x < c.w; ++x)
        ASSERT_TRUE(c.red(x, y) == 0 || c.red(x, y) == 128) << x << "," << y;  // never twice
  }
}

TEST(OverlayRaster, ShapesStayInsideTheImage) {
  Canvas c;
  ImageView v = c.view();
  draw_line(v, Pixel{-100, -50}, Pixel{500, 300}, 9, kHalfRed);
  draw_disc(v, Pixel{63, 47}, 30, kHalfRed);
  fill_polygon(v, {{Pixel{-10, -10}, Pixel{100, -10}, Pixel{100, 100}, Pixel{-10, 100}}}, kHalfRed);
  EXPECT_EQ(c.painted(), c.w * c.h);  // clipped, not written past the buffer (ASan checks)
}

TEST(OverlayRaster, AFilledSquareCoversItsArea) {
  Canvas c;
  ImageView v = c.view();
  fill_polygon(v, {{Pixel{10, 10}, Pixel{29, 10}, Pixel{29, 29}, Pixel{10, 29}}}, kHalfRed);
  EXPECT_EQ(c.painted(), 20 * 20);
  Canvas d;
  ImageView w = d.view();
  draw_disc(w, Pixel{30, 24}, 10, kHalfRed);
  EXPECT_NEAR(d.painted(), M_PI * 100, 25);
}

TEST(OverlayRaster, AnLShapeWithAHoleCoversItsAreaOnly) {
  Canvas c;
  ImageView v = c.view();
  // An L of 20x20 less its 10x10 upper-right quarter, with a 4x4 hole: 300 - 16 pixels.
  fill_polygon(v,
               {{Pixel{10, 10}, Pixel{29, 10}, Pixel{29, 19.5}, Pixel{19.5, 19.5}, Pixel{19.5, 29},
                 Pixel{10, 29}},
                {Pixel{11.5, 11.5}, Pixel{15.5, 11.5}, Pixel{15.5, 15.5}, Pixel{11.5, 15.5}}},
               kHalfRed);
  EXPECT_EQ(c.painted(), 300 - 16);
}

TEST(Projector, TheLookAtPointIsTheViewportsCentre) {
  // Straight down from 10 m over (3, 4), as the top camera looks; forward -z, up +y.
  mjvGLCamera cam{};
  cam.pos[0] = 3;
  cam.pos[1] = 4;
  cam.pos[2] = 10;
  cam.forward[2] = -1;
  cam.up[1] = 1;
  cam.frustum_center = 0;
  cam.frustum_bottom = -0.1f;
  cam.frustum_top = 0.1f;
  cam.frustum_near = 0.2f;
  cam.frustum_far = 50;
  const Projector project(cam, 640, 480);
  const auto c = project(3, 4, 0);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x, 319.5, 1e-6);
  EXPECT_NEAR(c->y, 239.5, 1e-6);
  // +x to the right, +y up the image; 1 m at 10 m depth spans 1/10 * near / half-height.
  const auto right = project(4, 4, 0), up = project(3, 5, 0);
  EXPECT_GT(right->x, c->x);
  EXPECT_NEAR(right->y, c->y, 1e-9);
  EXPECT_LT(up->y, c->y);
  EXPECT_NEAR(c->y - up->y, 240 * (0.1 * 0.2 / 0.1), 1e-6);
  EXPECT_FALSE(project(3, 4, 20)) << "behind the camera";
}

TEST(FrameEncoder, WritesEveryQueuedFrameAndReportsFailures) {
  const std::filesystem::path dir = test::temp_dir() / "encoder";
  std::filesystem::create_directories(dir);
  {
    FrameEncoder enc("", 16, 16, 10, 2);  // a queue of two: submit waits for the worker
    for (int k = 0; k < 6; ++k)
      enc.submit(std::vector<unsigned char>(16 * 16 * 3, static_cast<unsigned char>(k * 40)),
                 (dir / ("f" + std::to_string(k) + ".png")).string());
    enc.finish();
  }
  for (int k = 0; k < 6; ++k)
    EXPECT_TRUE(std::filesystem::exists(dir / ("f" + std::to_string(k) + ".png"))) << k;
  test::write_temp("encoder/a_file", "not a folder");
  FrameEncoder bad("", 16, 16, 10);
  bad.submit(std::vector<unsigned char>(16 * 16 * 3), (dir / "a_file" / "f.png").string());
  EXPECT_THROW(bad.finish(), std::runtime_error);
}

}  // namespace
}  // namespace snav::render
