#include "snav/render/egl_context.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace snav::render {
namespace {

TEST(EglContext, OpensHeadlessAndReportsRenderer) {
  // Skipped only where no EGL platform exists at all, and never where the set-up promises
  // one (SNAV_REQUIRE_EGL=1, as ./snav test sets it after installing Mesa): a broken render
  // path must fail, not read as "skipped".
  try {
    EglContext ctx;
    EXPECT_FALSE(ctx.renderer().empty());
    EXPECT_NE(ctx.renderer(), "?");
    std::cout << "GL_RENDERER: " << ctx.renderer() << " (" << ctx.platform() << ")\n";
  } catch (const EglUnavailable& e) {
    if (test::egl_required()) FAIL() << "SNAV_REQUIRE_EGL is set but: " << e.what();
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
