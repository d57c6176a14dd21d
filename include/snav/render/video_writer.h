// MP4 (H.264, yuv420p: plays in a browser) through ffmpeg started without a shell, and
// PNG frames.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "snav/os/child_process.h"

namespace snav::render {

/// Writes `rgb` (rows top-down, 3 bytes a pixel) as a PNG. Throws std::runtime_error.
void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int width,
               int height);

class VideoWriter {
 public:
  /// Starts `ffmpeg` reading raw RGB frames of width x height (even) at `fps`. Throws
  /// std::runtime_error when ffmpeg cannot be started, std::invalid_argument on a size.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();  // closes ffmpeg's input and waits; the file is complete afterwards
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Throws std::runtime_error, with what ffmpeg printed, when ffmpeg stopped reading.
  void add_frame(const std::vector<unsigned char>& rgb);
  /// Waits for ffmpeg; throws std::runtime_error when it failed.
  void close();
  int frames() const { return frames_; }

 private:
  std::unique_ptr<os::ChildProcess> ffmpeg_;
  std::string path_;
  int width_, height_, frames_ = 0;
};

}  // namespace snav::render
