#include "snav_render/egl_context.h"

#include <gtest/gtest.h>

namespace snav::render {
namespace {

TEST(EglContext, OpensHeadlessAndReportsRenderer) {
  try {
    EglContext ctx;
    EXPECT_FALSE(ctx.renderer().empty());
    EXPECT_NE(ctx.renderer(), "?");
    std::cout << "GL_RENDERER: " << ctx.renderer() << " (" << ctx.platform() << ")\n";
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "no usable EGL here: " << e.what();
  }
}

TEST(EglContext, RefusesUnknownPlatform) {
  EglOptions o;
  o.platform = "x11";
  EXPECT_THROW(EglContext{o}, std::invalid_argument);
}

}  // namespace
}  // namespace snav::render
