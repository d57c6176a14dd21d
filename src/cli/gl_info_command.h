// `snav gl-info`: opens the headless EGL context the renderer uses and prints GL_RENDERER.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace snav::cli {

void add_gl_info_command(CLI::App& app, std::function<int()>& run);

}  // namespace snav::cli
