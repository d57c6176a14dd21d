#include "snav/render/video_writer.h"

#include <png.h>

#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace snav::render {

namespace {
// What ffmpeg printed, on one line: its last words end with a newline.
std::string trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  return s;
}
}  // namespace

void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int w, int h) {
  if (rgb.size() != static_cast<std::size_t>(w) * h * 3)
    throw std::invalid_argument("PNG " + path + ": frame is not " + std::to_string(w) + "x" +
                                std::to_string(h) + " RGB");
  // libpng's fast mode (a quick deflate and row filter): a rendered frame in a few
  // milliseconds, where stb's writer took tens (BENCHMARKS.md, rendering).
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(w);
  image.height = static_cast<png_uint_32>(h);
  image.format = PNG_FORMAT_RGB;
  image.flags = PNG_IMAGE_FLAG_FAST;
  // Encoded in memory, then written as every output is: never through a link, never half.
  png_alloc_size_t size = 0;
  const auto fail = [&] {
    const std::string why = image.message;
    png_image_free(&image);
    throw std::runtime_error("cannot write " + path + ": " + why);
  };
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, rgb.data(), w * 3, nullptr)) fail();
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, rgb.data(), w * 3, nullptr))
    fail();
  bytes.resize(size);
  os::write_file_atomic(path, bytes);
}

VideoWriter::VideoWriter(const std::string& path, int w, int h, double fps)
    : path_(path), width_(w), height_(h) {
  if (w <= 0 || h <= 0 || w % 2 != 0 || h % 2 != 0)
    throw std::invalid_argument("video " + path + ": " + std::to_string(w) + "x" +
                                std::to_string(h) + " is not a positive even size (yuv420p)");
  file_ = std::make_unique<os::PendingFile>(path);
  const std::filesystem::path p(file_->temporary());
  // argv, no shell: the path reaches ffmpeg as one argument whatever it holds. "file:"
  // keeps a name such as "a:b.mp4" or "-x.mp4" from being read as a protocol or an option.
  ffmpeg_ = std::make_unique<os::ChildProcess>(
      std::vector<std::string>{"ffmpeg",
                               "-nostdin",
                               "-y",
                               "-loglevel",
                               "error",
                               "-f",
                               "rawvideo",
                               "-pix_fmt",
                               "rgb24",
                               "-s",
                               std::to_string(w) + "x" + std::to_string(h),
                               "-r",
                               std::to_string(fps),
                               "-i",
                               "pipe:0",
                               "-an",
                               "-c:v",
                               "libx264",
                               "-preset",
                               "ultrafast",
                               "-pix_fmt",
                               "yuv420p",
                               "-movflags",
                               "+faststart",
                               "-f",
                               "mp4",
                               "file:" + std::filesystem::absolute(p).string()});
}

VideoWriter::~VideoWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // A destructor does not throw; the temporary file goes with file_.
  }
}

void VideoWriter::add_frame(const std::vector<unsigned char>& rgb) {
  if (!ffmpeg_) throw std::runtime_error("video " + path_ + " is closed");
  // A frame of another size would shear every frame after it in the raw stream.
  if (rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw std::invalid_argument("video " + path_ + ": a frame of " + std::to_string(rgb.size()) +
                                " bytes, want " + std::to_string(width_) + "x" +
                                std::to_string(height_) + " RGB");
  if (!ffmpeg_->write(rgb.data(), rgb.size())) {
    const int rc = ffmpeg_->finish();
    const std::string said = trimmed(ffmpeg_->output());
    ffmpeg_.reset();
    throw std::runtime_error("ffmpeg stopped taking frames for " + path_ + " (status " +
                             std::to_string(rc) + (said.empty() ? "" : ": " + said) + ")");
  }
  ++frames_;
}

void VideoWriter::close() {
  if (!ffmpeg_) return;
  const int rc = ffmpeg_->finish();
  const std::string said = trimmed(ffmpeg_->output());
  ffmpeg_.reset();
  if (rc != 0)
    throw std::runtime_error("ffmpeg failed writing " + path_ + " (status " + std::to_string(rc) +
                             (said.empty() ? "" : ": " + said) + ")");
  file_->commit();
}

}  // namespace snav::render
