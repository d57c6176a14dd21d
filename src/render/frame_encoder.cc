#include "snav/render/frame_encoder.h"

#include <algorithm>
#include <stdexcept>

namespace snav::render {

FrameEncoder::FrameEncoder(const std::string& video, int width, int height, double fps,
                           std::size_t max_queued)
    : width_(width), height_(height), max_queued_(std::max<std::size_t>(1, max_queued)) {
  if (!video.empty()) video_.emplace(video, width, height, fps);
  worker_ = std::thread([this] { work(); });
}

FrameEncoder::~FrameEncoder() {
  try {
    finish();
  } catch (...) {
    // Reported by finish() to callers that ask; a destructor must not throw.
  }
}

void FrameEncoder::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

void FrameEncoder::submit(std::vector<unsigned char> frame, std::string png) {
  std::unique_lock<std::mutex> lock(mu_);
  rethrow_locked();
  if (closing_) throw std::logic_error("frame submitted after the encoder finished");
  space_.wait(lock, [this] { return queue_.size() < max_queued_ || error_; });
  rethrow_locked();
  queue_.push_back({std::move(frame), std::move(png)});
  ready_.notify_one();
}

void FrameEncoder::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      ready_.wait(lock, [this] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;  // closing and drained
      job = std::move(queue_.front());
      queue_.pop_front();
      space_.notify_one();
    }
    try {
      if (video_) video_->add_frame(job.frame);
      if (!job.png.empty()) write_png(job.png, job.frame, width_, height_);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu_);
      error_ = std::current_exception();
      queue_.clear();
      space_.notify_all();
      return;
    }
  }
}

void FrameEncoder::finish() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_) {
      rethrow_locked();
      return;
    }
    closing_ = true;
    ready_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
  std::lock_guard<std::mutex> lock(mu_);
  finished_ = true;
  rethrow_locked();
  if (video_) video_->close();
}

}  // namespace snav::render
