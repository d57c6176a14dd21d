// Renders a run off-screen with MuJoCo's renderer on a headless EGL context: a top-down view
// of the whole building and/or a camera that follows the robot, with overlays (planned path,
// the route's rooms F_R tinted, subproblem goals, the driven trail, contact points; closed
// doors are red in the scene) and a text line with time, status and speed. The overlays are
// drawn on the CPU over the read-back frame (overlay_raster.h), on top of the scene; frames
// go to PNG files and an MP4 from an encoder thread; a summary image of the whole run is
// written at the end.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "snav/map/global_map.h"
#include "snav/sim/run_observer.h"
#include "snav/render/egl_context.h"
#include "snav/render/frame_encoder.h"

namespace snav::render {

enum class CameraMode { Top, Follow, Both };
CameraMode parse_camera(const std::string& s);  // "top", "follow", "both"

struct RenderSettings {
  std::string frames_dir;  // PNG frames here ("" = none)
  int png_every = 1;       // every k-th frame as PNG
  std::string video;       // MP4 path ("" = none)
  std::string summary;     // summary PNG path ("" = none)
  CameraMode camera = CameraMode::Top;
  int width = 640, height = 480;  // per camera view
  double fps = 10;                // frames per simulated second
  EglOptions egl;

  void validate() const;  // throws std::invalid_argument
};

/// The top-down camera over the whole of `bounds` for a width x height view.
mjvCamera top_camera(const mjModel* model, const map::Box& bounds, int width, int height);

/// What to draw besides the world.
struct RenderOverlays {
  std::vector<map::Point> path;
  std::vector<sgraph::Id> route_rooms;
  std::vector<map::Point> subgoals;
};

class RunRenderer : public sim::RunObserver {
 public:
  RunRenderer(const map::GlobalMap& map, RenderOverlays overlays, const RenderSettings& settings);
  ~RunRenderer() override;

  void on_step(const mjModel* model, mjData* data, const sim::RunFrame& frame) override;
  void on_end(const mjModel* model, mjData* data, const sim::RunFrame& frame) override;

  int frames() const { return frames_; }
  const std::string& gl_renderer() const;
  /// The last frame rendered (rows top-down, RGB), for tests.
  const std::vector<unsigned char>& last_frame() const { return frame_; }
  int frame_width() const;
  int frame_height() const { return s_.height; }

 private:
  struct Gl;
  void ensure_gl(const mjModel* model);
  void render(const mjModel* model, mjData* data, const sim::RunFrame& frame);
  void draw_overlays(const mjvGLCamera& camera, int view, const sim::RunFrame& frame);

  const map::GlobalMap& map_;
  RenderOverlays overlays_;
  RenderSettings s_;
  std::unique_ptr<Gl> gl_;
  std::unique_ptr<FrameEncoder> encoder_;  // video and PNG frames, on its own thread
  std::vector<unsigned char> frame_, view_;
  double next_time_ = 0;
  int frames_ = 0;
};

}  // namespace snav::render
