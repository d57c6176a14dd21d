#include "render/overlay_raster.h"

#include <algorithm>
#include <cmath>

namespace snav::render {

namespace {

void normalize(double v[3]) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0)
    for (int k = 0; k < 3; ++k) v[k] /= n;
}

// The colour premultiplied by its alpha and the alpha's complement, in 1/256ths: a blend
// is then three multiply-adds per pixel (rounding to the channel's nearest step).
struct Blend {
  unsigned src[3];
  unsigned keep;
  explicit Blend(const Rgba& c) {
    const double a = std::clamp(static_cast<double>(c[3]), 0.0, 1.0);
    keep = static_cast<unsigned>(std::lround((1.0 - a) * 256.0));
    for (int k = 0; k < 3; ++k)
      src[k] = static_cast<unsigned>(
          std::lround(a * 256.0 * 255.0 * std::clamp(static_cast<double>(c[k]), 0.0, 1.0)));
  }
  void operator()(unsigned char* p) const {
    for (int k = 0; k < 3; ++k)
      p[k] = static_cast<unsigned char>((src[k] + keep * p[k] + 128) >> 8);
  }
};

void blend(ImageView& img, int x, int y, const Blend& b) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  b(img.data + static_cast<std::size_t>(y) * img.stride + 3 * x);
}

// Blends the pixels x0..x1 (inclusive, clipped) of row y.
void span(ImageView& img, int y, int x0, int x1, const Blend& b) {
  if (y < 0 || y >= img.height) return;
  x0 = std::max(x0, 0);
  x1 = std::min(x1, img.width - 1);
  unsigned char* row = img.data + static_cast<std::size_t>(y) * img.stride;
  for (int x = x0; x <= x1; ++x) b(row + 3 * x);
}

}  // namespace

Projector::Projector(const mjvGLCamera& cam, int width, int height)
    : width_(width), height_(height) {
  for (int k = 0; k < 3; ++k) {
    pos_[k] = cam.pos[k];
    fwd_[k] = cam.forward[k];
    up_[k] = cam.up[k];
  }
  normalize(fwd_);
  normalize(up_);
  // OpenGL's lookAt: right = forward x up.
  right_[0] = fwd_[1] * up_[2] - fwd_[2] * up_[1];
  right_[1] = fwd_[2] * up_[0] - fwd_[0] * up_[2];
  right_[2] = fwd_[0] * up_[1] - fwd_[1] * up_[0];
  normalize(right_);
  // mjr_render's frustum: left and right from the viewport's aspect ratio.
  const double half = 0.5 * double(width) / double(height) * (cam.frustum_top - cam.frustum_bottom);
  left_ = cam.frustum_center - half;
  right_edge_ = cam.frustum_center + half;
  bottom_ = cam.frustum_bottom;
  top_ = cam.frustum_top;
  near_ = cam.frustum_near;
}

std::optional<Pixel> Projector::operator()(double x, double y, double z) const {
  const double d[3] = {x - pos_[0], y - pos_[1], z - pos_[2]};
  const double depth = d[0] * fwd_[0] + d[1] * fwd_[1] + d[2] * fwd_[2];
  if (depth <= near_) return std::nullopt;
  const double xc = d[0] * right_[0] + d[1] * right_[1] + d[2] * right_[2];
  const double yc = d[0] * up_[0] + d[1] * up_[1] + d[2] * up_[2];
  const double xn = xc * near_ / depth, yn = yc * near_ / depth;
  const double u = (xn - left_) / (right_edge_ - left_), v = (yn - bottom_) / (top_ - bottom_);
  return Pixel{u * width_ - 0.5, (1.0 - v) * height_ - 0.5};
}

void draw_line(ImageView& img, Pixel a, Pixel b, double width, const Rgba& c) {
  // One run of pixels across the line per step along its major axis: every pixel of the
  // line is blended once. `steep` swaps the roles of x and y.
  const bool steep = std::abs(b.y - a.y) > std::abs(b.x - a.x);
  auto major = [steep](const Pixel& p) { return steep ? p.y : p.x; };
  auto minor = [steep](const Pixel& p) { return steep ? p.x : p.y; };
  if (major(a) > major(b)) std::swap(a, b);
  const double run = major(b) - major(a), rise = minor(b) - minor(a);
  // Half the width, measured along the minor axis.
  const double thick = 0.5 * std::max(1.0, width) * std::hypot(run, rise) / std::max(run, 1e-9);
  const int limit = (steep ? img.height : img.width) - 1;
  const Blend paint(c);
  const int m0 = std::max(0, static_cast<int>(std::lround(major(a))));
  const int m1 = std::min(limit, static_cast<int>(std::lround(major(b))));
  for (int m = m0; m <= m1; ++m) {
    const double centre = minor(a) + (run > 0 ? (m - major(a)) / run : 0.0) * rise;
    const int lo = static_cast<int>(std::lround(centre - thick + 0.5)),
              hi = static_cast<int>(std::lround(centre + thick - 0.5));
    if (steep) {
      span(img, m, lo, hi, paint);
    } else {
      for (int k = lo; k <= hi; ++k) blend(img, m, k, paint);
    }
  }
}

void draw_disc(ImageView& img, Pixel p, double r, const Rgba& c) {
  const Blend b(c);
  const int y0 = static_cast<int>(std::floor(p.y - r)), y1 = static_cast<int>(std::ceil(p.y + r));
  for (int y = y0; y <= y1; ++y) {
    const double h = r * r - (y - p.y) * (y - p.y);
    if (h < 0) continue;
    const double w = std::sqrt(h);
    span(img, y, static_cast<int>(std::ceil(p.x - w)), static_cast<int>(std::floor(p.x + w)), b);
  }
}

void fill_polygon(ImageView& img, const std::vector<std::vector<Pixel>>& rings, const Rgba& c) {
  const Blend b(c);
  double lo = 1e300, hi = -1e300;
  for (const auto& ring : rings)
    for (const Pixel& p : ring) {
      lo = std::min(lo, p.y);
      hi = std::max(hi, p.y);
    }
  if (!(lo <= hi)) return;
  const int y0 = std::max(0, static_cast<int>(std::ceil(lo))),
            y1 = std::min(img.height - 1, static_cast<int>(std::floor(hi)));
  std::vector<double> xs;
  for (int y = y0; y <= y1; ++y) {
    // Even-odd over every ring's crossings of the row. The row is sampled just inside the
    // polygon's extent, so that its first and last rows are painted as its inner rows are.
    const double ys = std::clamp(static_cast<double>(y), lo + 1e-9, hi - 1e-9);
    xs.clear();
    for (const auto& ring : rings)
      for (std::size_t k = 0; k < ring.size(); ++k) {
        const Pixel &p = ring[k], &q = ring[(k + 1) % ring.size()];
        if ((p.y <= ys) != (q.y <= ys)) xs.push_back(p.x + (ys - p.y) * (q.x - p.x) / (q.y - p.y));
      }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
      span(img, y, static_cast<int>(std::ceil(xs[k])), static_cast<int>(std::floor(xs[k + 1])), b);
  }
}

}  // namespace snav::render
