#include "snav/render/run_renderer.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "snav/sim/mjcf_names.h"
#include "snav/sim/mujoco_error_guard.h"
#include "snav/sim/rollout.h"
#include "render/overlay_raster.h"
#include "snav/render/video_writer.h"

namespace snav::render {

CameraMode parse_camera(const std::string& s) {
  if (s == "top") return CameraMode::Top;
  if (s == "follow") return CameraMode::Follow;
  if (s == "both") return CameraMode::Both;
  throw std::invalid_argument("unknown camera '" + s + "': use top, follow or both");
}

void RenderSettings::validate() const {
  // The scene's off-screen buffer is 1920 x 1080 (mjcf_builder's <visual><global>).
  if (width < 16 || height < 16 || width > 1920 || height > 1080 || width % 2 || height % 2)
    throw std::invalid_argument("render size " + std::to_string(width) + "x" +
                                std::to_string(height) + ": must be even, from 16x16 to 1920x1080");
  if (!(fps > 0 && fps <= 120))
    throw std::invalid_argument("render fps must be in (0, 120] frames per simulated second");
  if (png_every < 1) throw std::invalid_argument("png_every must be >= 1");
}

struct RunRenderer::Gl {
  EglContext egl;
  mjvScene scn;
  mjrContext con;
  mjvOption opt;
  mjvCamera top, follow;
  int robot_body = -1;

  explicit Gl(const EglOptions& o) : egl(o) {
    mjv_defaultScene(&scn);
    mjr_defaultContext(&con);
    mjv_defaultOption(&opt);
    mjv_defaultCamera(&top);
    mjv_defaultCamera(&follow);
  }
  ~Gl() {
    mjr_freeContext(&con);
    mjv_freeScene(&scn);
  }
};

RunRenderer::RunRenderer(const map::GlobalMap& map, RenderOverlays overlays,
                         const RenderSettings& s)
    : map_(map), overlays_(std::move(overlays)), s_(s) {
  s_.validate();
}

RunRenderer::~RunRenderer() = default;

int RunRenderer::frame_width() const {
  return s_.camera == CameraMode::Both ? 2 * s_.width : s_.width;
}

const std::string& RunRenderer::gl_renderer() const {
  static const std::string none = "(not started)";
  return gl_ ? gl_->egl.renderer() : none;
}

mjvCamera top_camera(const mjModel* m, const map::Box& bb, int width, int height) {
  // Top-down over the whole building, x to the right and y up.
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  const double cx = 0.5 * (bb.min_corner().x() + bb.max_corner().x()),
               cy = 0.5 * (bb.min_corner().y() + bb.max_corner().y());
  const double ex = bb.max_corner().x() - bb.min_corner().x() + 1.0,
               ey = bb.max_corner().y() - bb.min_corner().y() + 1.0;
  const double fovy = m->vis.global.fovy * M_PI / 180.0;
  const double aspect = double(width) / height;
  cam.type = mjCAMERA_FREE;
  cam.lookat[0] = cx;
  cam.lookat[1] = cy;
  cam.lookat[2] = 0;
  cam.elevation = -90;
  cam.azimuth = 90;
  cam.distance = std::max(ey, ex / aspect) / (2 * std::tan(fovy / 2)) + 2.5;  // + the wall height
  return cam;
}

void RunRenderer::ensure_gl(const mjModel* m) {
  if (gl_) return;
  gl_ = std::make_unique<Gl>(s_.egl);
  std::cerr << "render: GL_RENDERER " << gl_->egl.renderer() << " (" << gl_->egl.platform()
            << ")\n";
  Gl& gl = *gl_;
  sim::guarded([&] {
    mjv_makeScene(m, &gl.scn, 8000);
    mjr_makeContext(m, &gl.con, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &gl.con);
  });
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (sim::mjcf::has_prefix(name, sim::mjcf::kRobotPrefix) && m->body_parentid[b] == 0)
      gl_->robot_body = b;
  }
  gl_->top = top_camera(m, map_.bounds(), s_.width, s_.height);
  gl_->follow.type = mjCAMERA_TRACKING;
  gl_->follow.trackbodyid = gl_->robot_body;
  gl_->follow.distance = 3.0;
  gl_->follow.elevation = -35;
}

void RunRenderer::draw_overlays(const mjvGLCamera& camera, int v, const sim::RunFrame& f) {
  const int W = s_.width, H = s_.height;
  ImageView img{frame_.data() + static_cast<std::size_t>(v) * W * 3, W, H, frame_width() * 3};
  const Projector project(camera, W, H);
  static const Rgba path_rgba{0.10f, 0.40f, 1.00f, 0.9f}, trail_rgba{1.00f, 0.55f, 0.05f, 0.9f},
      goal_rgba{1.00f, 0.50f, 0.00f, 1.0f}, room_rgba{0.20f, 0.80f, 0.30f, 0.30f},
      contact_rgba{1.00f, 0.05f, 0.05f, 1.0f}, mended_rgba{0.85f, 0.10f, 0.85f, 0.9f},
      robot_rgba{0.00f, 0.90f, 0.80f, 1.0f}, robot_edge_rgba{0.05f, 0.05f, 0.05f, 1.0f};
  auto polyline = [&](const std::vector<map::Point>& p, double z, double width, const Rgba& c) {
    for (std::size_t k = 1; k < p.size(); ++k) {
      const auto a = project(p[k - 1].x(), p[k - 1].y(), z), b = project(p[k].x(), p[k].y(), z);
      if (a && b) draw_line(img, *a, *b, width, c);
    }
  };
  // A radius in pixels: the projected distance of a point `r` metres to its side.
  auto disc = [&](double x, double y, double z, double r, const Rgba& c) {
    const auto p = project(x, y, z), q = project(x + r, y, z);
    if (p && q) draw_disc(img, *p, std::max(1.5, std::hypot(q->x - p->x, q->y - p->y)), c);
  };
  // The rooms' tint only from above: drawn over the scene, it would cover the walls of a
  // view from the side.
  const bool above = camera.forward[2] < -0.99f;
  for (sgraph::Id id : overlays_.route_rooms)
    if (const map::RoomContour* r = above ? map_.room(id) : nullptr) {
      std::vector<std::vector<Pixel>> rings;
      auto add_ring = [&](const auto& ring) {
        rings.emplace_back();
        for (const map::Point& c : ring)
          if (const auto px = project(c.x(), c.y(), 0.006)) rings.back().push_back(*px);
      };
      add_ring(r->polygon.outer());
      for (const auto& inner : r->polygon.inners()) add_ring(inner);
      fill_polygon(img, rings, room_rgba);
    }
  polyline(overlays_.path, 0.03, 4, path_rgba);
  // A replan's path, once it differs from the first plan's, in magenta.
  if (f.path && f.path->size() >= 2 &&
      (overlays_.path.empty() || f.path->size() != overlays_.path.size() ||
       boost::geometry::distance(f.path->back(), overlays_.path.back()) > 1e-9 ||
       boost::geometry::distance(f.path->front(), overlays_.path.front()) > 1e-9))
    polyline(*f.path, 0.03, 5, mended_rgba);
  for (const map::Point& g : overlays_.subgoals) disc(g.x(), g.y(), 0.08, 0.08, goal_rgba);
  if (f.trajectory) {
    const auto& t = *f.trajectory;
    const std::size_t step = std::max<std::size_t>(1, t.size() / 500);
    for (std::size_t k = step; k < t.size(); k += step) {
      const auto a = project(t[k - step].x, t[k - step].y, 0.05), b = project(t[k].x, t[k].y, 0.05);
      if (a && b) draw_line(img, *a, *b, 3, trail_rgba);
    }
  }
  if (f.contacts)
    for (const sim::ContactEvent& c : *f.contacts) disc(c.x, c.y, 0.2, 0.07, contact_rgba);
  // The robot last, over the path and trail that would hide it, in a colour no overlay
  // uses, its footprint with a dark rim and a dark line to the front for its heading.
  if (above) {
    const double r = f.footprint_radius > 0 ? f.footprint_radius : 0.15;
    const auto c = project(f.pose.x, f.pose.y, 0.3), rim = project(f.pose.x + r, f.pose.y, 0.3);
    if (c && rim) {
      // At least 7 pixels across, so that a small frame of a big building still shows it.
      const double px = std::max(7.0, std::hypot(rim->x - c->x, rim->y - c->y));
      draw_disc(img, *c, px, robot_edge_rgba);
      draw_disc(img, *c, px - 2, robot_rgba);
      const double dx = std::cos(f.pose.yaw), dy = std::sin(f.pose.yaw);
      const auto ahead = project(f.pose.x + r * dx, f.pose.y + r * dy, 0.3);
      if (ahead) {
        const double ax = ahead->x - c->x, ay = ahead->y - c->y, n = std::hypot(ax, ay);
        if (n > 0) draw_line(img, *c, Pixel{c->x + 1.3 * px * ax / n, c->y + 1.3 * px * ay / n}, 3, robot_edge_rgba);
      }
    }
  }
}

void RunRenderer::render(const mjModel* m, mjData* d, const sim::RunFrame& f) {
  ensure_gl(m);
  const int W = s_.width, H = s_.height;
  std::vector<CameraMode> views;
  if (s_.camera != CameraMode::Follow) views.push_back(CameraMode::Top);
  if (s_.camera != CameraMode::Top) views.push_back(CameraMode::Follow);
  frame_.resize(static_cast<std::size_t>(frame_width()) * H * 3);
  view_.resize(static_cast<std::size_t>(W) * H * 3);
  for (std::size_t v = 0; v < views.size(); ++v) {
    mjvCamera& cam = views[v] == CameraMode::Top ? gl_->top : gl_->follow;
    if (views[v] == CameraMode::Follow) cam.azimuth = f.pose.yaw * 180.0 / M_PI;
    const mjrRect vp = {0, 0, W, H};
    char text[160];
    // The command next to the motion: a robot that cannot follow shows it at a glance.
    std::snprintf(text, sizeof text, "t %.1f s   %s   v cmd %.2f / meas %.2f m/s   slip %.0f%%",
                  f.time, f.status, f.speed, f.measured_speed, 100 * f.slip);
    Gl& gl = *gl_;
    unsigned char* pixels = view_.data();
    sim::guarded([&] {
      mjv_updateScene(m, d, &gl.opt, nullptr, &cam, mjCAT_ALL, &gl.scn);
      mjr_render(vp, &gl.scn, &gl.con);
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, vp, text, nullptr, &gl.con);
      mjr_readPixels(pixels, nullptr, vp, &gl.con);
    });
    // OpenGL rows run bottom-up; images top-down. Views sit side by side.
    for (int y = 0; y < H; ++y)
      std::memcpy(&frame_[(static_cast<std::size_t>(y) * frame_width() + v * W) * 3],
                  &view_[static_cast<std::size_t>(H - 1 - y) * W * 3],
                  static_cast<std::size_t>(W) * 3);
    draw_overlays(mjv_averageCamera(gl_->scn.camera, gl_->scn.camera + 1), static_cast<int>(v), f);
  }
}

void RunRenderer::on_step(const mjModel* m, mjData* d, const sim::RunFrame& f) {
  if (f.time + 1e-9 < next_time_) return;
  next_time_ += 1.0 / s_.fps;
  render(m, d, f);
  std::string png;
  if (!s_.frames_dir.empty() && frames_ % s_.png_every == 0) {
    char name[64];
    std::snprintf(name, sizeof name, "/frame_%06d.png", frames_);
    png = s_.frames_dir + name;
  }
  if (!s_.video.empty() || !png.empty()) {
    if (!encoder_)
      encoder_ = std::make_unique<FrameEncoder>(s_.video, frame_width(), s_.height, s_.fps);
    encoder_->submit(frame_, std::move(png));  // a copy: the next frame reuses frame_
  }
  ++frames_;
}

void RunRenderer::on_end(const mjModel* m, mjData* d, const sim::RunFrame& f) {
  if (!s_.summary.empty()) {
    const CameraMode mode = s_.camera;
    // The summary is the top-down view with the whole trail; the last frame of the run
    // stays what last_frame() holds (the summary is narrower when both views are drawn).
    std::vector<unsigned char> last = frame_;
    s_.camera = CameraMode::Top;
    render(m, d, f);
    write_png(s_.summary, frame_, frame_width(), s_.height);
    s_.camera = mode;
    frame_ = std::move(last);
  }
  if (encoder_) encoder_->finish();
}

}  // namespace snav::render
