// snav: the command-line entry point. The one place that turns exceptions into exit codes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>

#include "cli/bench_command.h"
#include "cli/demo_command.h"
#include "cli/exit_codes.h"
#include "cli/export_command.h"
#include "cli/grid_command.h"
#include "cli/import_command.h"
#include "cli/map_command.h"
#include "cli/merge_command.h"
#include "cli/plan_command.h"
#include "cli/regress_command.h"
#include "cli/run_command.h"
#include "cli/scene_command.h"
#include "cli/setting_flags.h"
#include "cli/stress_command.h"
#include "snav/build_info.h"
#include "snav/os/input_file.h"
#include "snav/os/output_file.h"
#ifdef SNAV_WITH_RENDER
#include "cli/gl_info_command.h"
#endif
#include "snav/sgraph/scene_error.h"

int main(int argc, char** argv) {
  using namespace snav::cli;
  // A reader that goes away (ffmpeg dying, `| head`) makes writes fail with EPIPE, which
  // the writer reports, instead of killing a campaign between two results.
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"snav: S-Nav semantic-geometric planning in a physics-in-the-loop harness"};
  app.set_version_flag("--version", std::string("snav ") + snav::kVersion);
  app.require_subcommand(1);
  std::function<int()> run;
  add_map_command(app, run);
  add_plan_command(app, run);
  add_bench_command(app, run);
  add_scene_command(app, run);
  add_run_command(app, run);
  add_regress_command(app, run);
  add_merge_command(app, run);
  add_stress_command(app, run);
  add_demo_command(app, run);
  add_grid_command(app, run);
  add_import_command(app, run);
  add_export_command(app, run);
#ifdef SNAV_WITH_RENDER
  add_gl_info_command(app, run);
#endif
  // CLI11 would call an unknown first word "A subcommand is required"; name it instead.
  const std::vector<const CLI::App*> subs =
      static_cast<const CLI::App&>(app).get_subcommands([](const CLI::App*) { return true; });
  const auto known = [&subs](const std::string& w) {
    return std::any_of(subs.begin(), subs.end(),
                       [&w](const CLI::App* sub) { return sub->check_name(w); });
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::string names;
    for (const CLI::App* sub : subs) names += (names.empty() ? "" : ", ") + sub->get_name();
    std::cerr << "error: unknown subcommand '" << argv[1] << "' (fix: use one of " << names
              << "; see snav --help)\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitDone : kExitBadInput;
  }
  try {
    // Every file the command reads is remembered: no output of it may replace one.
    const snav::os::InputRecord inputs;
    const int rc = run ? run() : kExitBadInput;
    // A result printed into a full disk or a closed pipe is lost: say so, do not exit 0.
    std::cout.flush();
    if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
      std::cerr << "error: the standard output could not be written (fix: send it to a "
                   "file or pipe that takes it)\n";
      return kExitBadInput;
    }
    return rc;
  } catch (const snav::sgraph::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << snav::cli::name_flags(e.what()) << "\n";
    return kExitBadInput;
  } catch (const snav::os::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // An output path that cannot be made (a file where a folder should be, no permission).
    std::cerr << "error: " << e.path1().string() << ": " << e.code().message()
              << " (fix: give a path in a folder you can write)\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (fix: a smaller input, or more memory)\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    // Not the input's fault as far as the program can tell: its own or a library's error.
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
