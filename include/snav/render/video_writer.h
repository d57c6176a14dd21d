// MP4 (H.264, yuv420p: plays in a browser) through ffmpeg started without a shell, and
// PNG frames.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "snav/os/child_process.h"
#include "snav/os/output_file.h"

namespace snav::render {

/// Writes `rgb` (rows top-down, 3 bytes a pixel) as a PNG, atomically (os::write_file_atomic).
/// Throws std::runtime_error, os::OutputError where the file cannot be written.
void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int width,
               int height);

class VideoWriter {
 public:
  /// Starts `ffmpeg` reading raw RGB frames of width x height (even) at `fps`, writing a
  /// temporary file beside `path` (os::PendingFile) that close() renames into place. Throws
  /// std::runtime_error when ffmpeg cannot be started, std::invalid_argument on a size,
  /// os::OutputError when `path` cannot be an output.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();  // close(), its errors swallowed: the frames so far are kept
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Throws std::runtime_error, with what ffmpeg printed, when ffmpeg stopped reading.
  void add_frame(const std::vector<unsigned char>& rgb);
  /// Waits for ffmpeg; throws std::runtime_error when it failed.
  void close();
  int frames() const { return frames_; }

 private:
  std::unique_ptr<os::PendingFile> file_;
  std::unique_ptr<os::ChildProcess> ffmpeg_;
  std::string path_;
  int width_, height_, frames_ = 0;
};

}  // namespace snav::render
