#include "cli/gl_info_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "snav/render/egl_context.h"

namespace snav::cli {

void add_gl_info_command(CLI::App& app, std::function<int()>& run) {
  auto opts = std::make_shared<render::EglOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd =
      app.add_subcommand("gl-info", "Open a headless EGL context and print the GL renderer");
  cmd->add_option("--platform", opts->platform, "auto, device or surfaceless")
      ->capture_default_str();
  cmd->add_option("--device", opts->device, "EGL device index (device platform)")
      ->capture_default_str();
  cmd->add_flag("--json", *json, "Print as JSON");
  cmd->callback([opts, json, &run] {
    run = [opts, json] {
      render::EglContext ctx(*opts);
      if (*json) {
        std::cout << nlohmann::json{{"platform", ctx.platform()},
                                    {"gl_renderer", ctx.renderer()},
                                    {"gl_version", ctx.gl_version()}}
                         .dump(2)
                  << "\n";
      } else {
        std::cout << "EGL platform: " << ctx.platform() << "\nGL_RENDERER: " << ctx.renderer()
                  << "\nGL_VERSION: " << ctx.gl_version() << "\n";
      }
      return kExitDone;
    };
  });
}

}  // namespace snav::cli
