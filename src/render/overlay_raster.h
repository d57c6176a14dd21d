// Overlays drawn on the CPU into a rendered frame: a software rasteriser (Mesa's
// llvmpipe) spent as long on a few hundred overlay geoms as on the whole scene, while these
// few lines, discs and tinted quads cost well under a millisecond here. Free functions over
// an image view; the projection follows the camera MuJoCo rendered the frame with.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <optional>
#include <vector>

namespace snav::render {

/// A view into an RGB image (3 bytes a pixel, rows top-down), `stride` bytes a row.
struct ImageView {
  unsigned char* data = nullptr;
  int width = 0, height = 0;
  int stride = 0;
};

/// Colour with alpha in [0, 1].
using Rgba = std::array<float, 4>;

struct Pixel {
  double x, y;  // column and row (top-down), sub-pixel
};

/// Projects world points as mjr_render draws them: OpenGL's frustum of `camera` (the
/// average of the scene's two eyes) over a viewport of width x height.
class Projector {
 public:
  Projector(const mjvGLCamera& camera, int width, int height);
  /// The pixel of (x, y, z); nullopt behind the near plane.
  std::optional<Pixel> operator()(double x, double y, double z) const;

 private:
  double pos_[3], fwd_[3], up_[3], right_[3];
  double left_, right_edge_, bottom_, top_, near_;
  int width_, height_;
};

/// A line `width` pixels wide from a to b, each pixel blended once.
void draw_line(ImageView& img, Pixel a, Pixel b, double width, const Rgba& c);
/// A filled disc.
void draw_disc(ImageView& img, Pixel centre, double radius, const Rgba& c);
/// A filled polygon of any shape: the pixels inside an odd number of `rings` (an outline and
/// its holes; vertices in order, either direction).
void fill_polygon(ImageView& img, const std::vector<std::vector<Pixel>>& rings, const Rgba& c);

}  // namespace snav::render
