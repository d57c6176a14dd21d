#include "snav/render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace snav::render {

struct EglContext::Handles {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  ~Handles() {
    if (display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
    eglReleaseThread();  // this thread's EGL state, which eglTerminate leaves behind
  }
};

namespace {

EGLDisplay device_display(int index, std::string& why) {
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!query_devices || !get_platform_display) {
    why += "device platform: EGL_EXT_device_enumeration not offered; ";
    return EGL_NO_DISPLAY;
  }
  EGLint n = 0;
  if (!query_devices(0, nullptr, &n) || n == 0) {
    why += "device platform: no EGL devices; ";
    return EGL_NO_DISPLAY;
  }
  std::vector<EGLDeviceEXT> devices(n);
  query_devices(n, devices.data(), &n);
  if (index < 0 || index >= n) {
    why +=
        "device platform: device " + std::to_string(index) + " out of " + std::to_string(n) + "; ";
    return EGL_NO_DISPLAY;
  }
  return get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[index], nullptr);
}

EGLDisplay surfaceless_display(std::string& why) {
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) {
    why += "surfaceless: eglGetPlatformDisplayEXT missing; ";
    return EGL_NO_DISPLAY;
  }
  return get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

/// Keeps the GL driver modules EGL loaded (Mesa's dri/gallium drivers) mapped until the
/// process exits. eglTerminate unloads them, and LeakSanitizer then reports the driver's
/// still-referenced allocations as leaks it cannot even name ("<unknown module>"). Pinned,
/// their globals stay visible and nothing is reported; a normal run loses nothing either.
void pin_driver_modules() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        const std::string name = info->dlpi_name ? info->dlpi_name : "";
        if (name.find("/dri/") != std::string::npos || name.find("gallium") != std::string::npos ||
            name.find("nvidia") != std::string::npos)
          dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
}

bool initialise(EGLDisplay d) {
  EGLint major = 0, minor = 0;
  return d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor);
}

}  // namespace

EglContext::EglContext(const EglOptions& options) : h_(std::make_unique<Handles>()) {
  std::string platform = options.platform;
  if (const char* env = std::getenv("SNAV_EGL_PLATFORM")) platform = env;
  int device = options.device;
  if (const char* env = std::getenv("SNAV_EGL_DEVICE")) device = std::atoi(env);
  if (platform != "auto" && platform != "device" && platform != "surfaceless")
    throw std::invalid_argument("EGL platform '" + platform + "': use auto, device or surfaceless");

  std::string why;
  if (platform == "auto" || platform == "device") {
    EGLDisplay d = device_display(device, why);
    if (initialise(d)) {
      h_->display = d;
      platform_ = "device " + std::to_string(device);
    } else if (d != EGL_NO_DISPLAY) {
      why += "device platform: eglInitialize failed; ";
    }
  }
  if (h_->display == EGL_NO_DISPLAY && (platform == "auto" || platform == "surfaceless")) {
    EGLDisplay d = surfaceless_display(why);
    if (initialise(d)) {
      h_->display = d;
      platform_ = "surfaceless";
    } else {
      why += "surfaceless: eglInitialize failed; ";
    }
  }
  if (h_->display == EGL_NO_DISPLAY) throw EglUnavailable("no usable EGL platform: " + why);

  const EGLint config_attribs[] = {EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_ALPHA_SIZE,
                                   8,
                                   EGL_DEPTH_SIZE,
                                   24,
                                   EGL_STENCIL_SIZE,
                                   8,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(h_->display, config_attribs, &config, 1, &n) || n < 1) {
    // Surfaceless Mesa may offer no config; a config-less context works there.
    config = EGL_NO_CONFIG_KHR;
  }
  if (!eglBindAPI(EGL_OPENGL_API))
    throw std::runtime_error("EGL (" + platform_ + "): eglBindAPI(OpenGL) failed");
  h_->context = eglCreateContext(h_->display, config, EGL_NO_CONTEXT, nullptr);
  if (h_->context == EGL_NO_CONTEXT)
    throw std::runtime_error("EGL (" + platform_ + "): eglCreateContext failed, error 0x" +
                             std::to_string(eglGetError()));
  if (!eglMakeCurrent(h_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, h_->context))
    throw std::runtime_error("EGL (" + platform_ + "): eglMakeCurrent without a surface failed");
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  renderer_ = r ? r : "?";
  version_ = v ? v : "?";
  pin_driver_modules();
}

EglContext::~EglContext() = default;

}  // namespace snav::render
