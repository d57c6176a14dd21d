// Encodes frames off the simulation thread: PNG compression and the pipe to ffmpeg
// run on a worker, behind a bounded queue. A full queue makes the simulation wait (frames
// are never dropped); a worker's failure is rethrown on the next call.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "snav/render/video_writer.h"

namespace snav::render {

class FrameEncoder {
 public:
  /// `video` "" for none; frames are width x height RGB, rows top-down. Throws
  /// std::runtime_error when ffmpeg cannot be started.
  FrameEncoder(const std::string& video, int width, int height, double fps,
               std::size_t max_queued = 8);
  ~FrameEncoder();  // finishes; errors are reported by finish() only
  FrameEncoder(const FrameEncoder&) = delete;
  FrameEncoder& operator=(const FrameEncoder&) = delete;

  /// Queues a frame for the video (when there is one) and, with `png` not "", as that PNG.
  void submit(std::vector<unsigned char> frame, std::string png);
  /// Writes what is queued and closes the video; throws std::runtime_error for any failure.
  void finish();

 private:
  struct Job {
    std::vector<unsigned char> frame;
    std::string png;
  };
  void work();
  void rethrow_locked();

  std::optional<VideoWriter> video_;
  int width_, height_;
  std::size_t max_queued_;
  mutable std::mutex mu_;
  std::condition_variable ready_, space_;
  std::deque<Job> queue_;
  bool closing_ = false, finished_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace snav::render
