#include "snav_render/video_writer.h"

#include <png.h>

#include <filesystem>
#include <stdexcept>

namespace snav::render {

void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int w, int h) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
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
  if (!png_image_write_to_file(&image, path.c_str(), 0, rgb.data(), w * 3, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw std::runtime_error("cannot write " + path + ": " + why);
  }
}

void VideoWriter::PipeCloser::operator()(FILE* f) const {
  if (f) pclose(f);
}

VideoWriter::VideoWriter(const std::string& path, int w, int h, double fps)
    : path_(path), width_(w), height_(h) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  // Even sizes for yuv420p; the path is quoted for the shell.
  const std::string cmd =
      "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " + std::to_string(w) + "x" +
      std::to_string(h) + " -r " + std::to_string(fps) +
      " -i - -an -c:v libx264 -preset ultrafast -pix_fmt yuv420p -movflags +faststart '" + path +
      "'";
  pipe_.reset(popen(cmd.c_str(), "w"));
  if (!pipe_)
    throw std::runtime_error("cannot start ffmpeg for " + path + " (is ffmpeg installed?)");
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::add_frame(const std::vector<unsigned char>& rgb) {
  if (!pipe_) throw std::runtime_error("video " + path_ + " is closed");
  // A frame of another size would shear every frame after it in the raw stream.
  if (rgb.size() != static_cast<std::size_t>(width_) * height_ * 3)
    throw std::invalid_argument("video " + path_ + ": a frame of " + std::to_string(rgb.size()) +
                                " bytes, want " + std::to_string(width_) + "x" +
                                std::to_string(height_) + " RGB");
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_.get()) != rgb.size())
    throw std::runtime_error("ffmpeg stopped taking frames for " + path_);
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) return;
  const int rc = pclose(pipe_.release());
  if (rc != 0)
    throw std::runtime_error("ffmpeg failed writing " + path_ + " (status " + std::to_string(rc) +
                             ")");
}

}  // namespace snav::render
