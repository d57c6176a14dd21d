// A headless OpenGL context through EGL, with no display and no window: the EGL device
// platform (EGL_EXT_device_enumeration + EGL_PLATFORM_DEVICE_EXT) where a GPU driver offers
// it, else Mesa's surfaceless platform. RAII: the display and context are released on
// destruction.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace snav::render {

struct EglOptions {
  /// "auto" (device, then surfaceless), "device" or "surfaceless". Environment
  /// SNAV_EGL_PLATFORM overrides it.
  std::string platform = "auto";
  /// Index of the EGL device to use on the device platform. Environment SNAV_EGL_DEVICE
  /// overrides it.
  int device = 0;
};

/// No EGL platform initialises here (no driver, no device): rendering is not possible on
/// this machine. Any other EGL failure is a plain std::runtime_error: a fault, not an absence.
class EglUnavailable : public std::runtime_error {
 public:
  explicit EglUnavailable(const std::string& what) : std::runtime_error(what) {}
};

class EglContext {
 public:
  /// Creates and makes current an OpenGL (desktop) context. Throws EglUnavailable with
  /// what was tried when no EGL platform is usable, std::runtime_error when one is but a
  /// context cannot be made on it.
  explicit EglContext(const EglOptions& options = {});
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// GL_RENDERER, GL_VERSION and the platform used, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }
  const std::string& gl_version() const { return version_; }
  const std::string& platform() const { return platform_; }

 private:
  struct Handles;
  std::unique_ptr<Handles> h_;
  std::string renderer_, version_, platform_;
};

}  // namespace snav::render
