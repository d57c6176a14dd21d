#include "cli/run_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/planner_options.h"
#include "cli/scene_options.h"
#include "cli/setting_flags.h"
#include "snav/build_info.h"
#include "snav/eval/trajectory_file.h"
#include "snav/harness/case_runner.h"
#include "snav/harness/jobs.h"
#include "snav/harness/map_summary.h"
#include "snav/harness/plan_report.h"
#include "snav/harness/run_report.h"
#include "snav/nav/replanning_navigator.h"
#include "snav/os/child_process.h"
#include "snav/os/output_file.h"
#include "snav/planner/path_file.h"
#include "snav/planner/snav_planner.h"
#include "snav/semantic/endpoint.h"
#include "snav/sim/drive_limits.h"
#include "snav/sim/tracking_bound.h"
#include "snav/sim/urdf_importer.h"
#ifdef SNAV_WITH_RENDER
#include "snav/harness/plan_overlays.h"
#endif

namespace snav::cli {
namespace {

struct RunArgs {
  SceneOptions scene;
  PlannerOptions planner;
  sim::RunSettings run;
  std::string from, to, robot = std::string(kSourceDir) + "/models/diffbot.urdf";
  std::vector<sgraph::Id> block;
  std::vector<std::string> doors;
  double margin = sim::kDefaultMargin;
  bool json = false, no_replan = false;
  // Given on the command line (an empty value too, which is refused).
  bool media_options_given = false;  // --camera, --size, --fps or --png-every
  bool trajectory_given = false, trajectory_format_given = false, render_given = false,
       video_given = false;
  std::string trajectory, trajectory_format = "csv", path;
  std::string render_dir, video, camera = "top", size = "640x480";
  double fps = 10;
  int png_every = 1;
};

/// "ID:close@T", "ID:close~D", "ID:open@T", "ID:open~D" (@ simulated seconds, ~ metres from
/// the robot), e.g. 106:close~2.5.
sim::DoorEvent parse_door_event(const std::string& spec) {
  sim::DoorEvent e;
  char verb[8] = {0}, how = 0, tail = 0;
  double value = 0;
  if (std::sscanf(spec.c_str(), "%ld:%5[a-z]%c%lf%c", &e.door, verb, &how, &value, &tail) != 4 ||
      (std::string(verb) != "close" && std::string(verb) != "open") || (how != '@' && how != '~') ||
      !std::isfinite(value) || value < 0 || (how == '~' && value == 0))
    throw std::invalid_argument("--door '" + spec +
                                "': give ID:close@SECONDS, ID:close~METRES, ID:open@... or "
                                "ID:open~..., e.g. 106:close~2.5");
  e.closed = std::string(verb) == "close";
  (how == '@' ? e.time : e.within) = value;
  return e;
}

/// "WxH" in whole pixels, nothing else: sscanf's %d would wrap 4294967936 to 640 and
/// ignore a tail such as "x3".
/// The video path, checked before the run: a video that is not an .mp4, and a missing
/// ffmpeg are refused now, not after the run has been driven.
[[maybe_unused]] void check_video(const std::string& video) {
  if (video.empty()) return;
  std::string ext = std::filesystem::path(video).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".mp4")
    throw std::invalid_argument("--video " + video + ": must end in .mp4 (H.264 in MP4)");
  if (os::run_process({"ffmpeg", "-version"}).status != 0)
    throw std::invalid_argument(
        "--video/--render: ffmpeg cannot be started (fix: install "
        "ffmpeg, or drop --video and --render)");
}

[[maybe_unused]] void parse_frame_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 5 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (x == std::string::npos || !digits(text.substr(0, x)) || !digits(text.substr(x + 1)))
    throw std::invalid_argument("--size '" + text + "': give WxH in pixels, e.g. 640x480");
  width = std::stoi(text.substr(0, x));
  height = std::stoi(text.substr(x + 1));
}

int run_run(const RunArgs& a) {
  harness::CaseSpec spec;
  spec.scene = a.scene;
  spec.robot = a.robot;
  spec.from = a.from;
  spec.to = a.to;
  spec.planner = a.planner.resolve();  // --radius: the least radius planned for
  spec.margin = a.margin;
  spec.run = a.run;
  for (const std::string& d : a.doors) spec.run.door_events.push_back(parse_door_event(d));
  spec.run.validate();
  spec.block = a.block;
  spec.replan = !a.no_replan;
  if (a.path.empty() && (a.from.empty() || a.to.empty()))
    throw std::invalid_argument("run: give --from and --to, or --path FILE");
  if (!a.path.empty()) {
    const planner::PathFile file = planner::load_path_file(a.path);
    if (file.duplicates)
      std::cerr << "warning: " << a.path << ": " << file.duplicates
                << " repeated waypoint(s) dropped\n";
    if (!file.frame_id.empty() && file.frame_id != "map")
      std::cerr << "warning: " << a.path << ": the path is in frame '" << file.frame_id
                << "'; it is driven as if in the scene's frame\n";
    spec.path = file.points;
    spec.path_source = a.path;
  }
  const eval::TrajectoryFormat trajectory_format =
      eval::parse_trajectory_format(a.trajectory_format);
  if (a.trajectory_format_given && a.trajectory.empty())
    throw std::invalid_argument(
        "--trajectory-format is for --trajectory FILE (fix: give --trajectory, or drop the "
        "format)");
  if (a.media_options_given && !a.render_given && !a.video_given)
    throw std::invalid_argument(
        "--camera, --size, --fps and --png-every shape the media of --render DIR or --video "
        "FILE, and neither was given (fix: add --render DIR or --video FILE, or drop them)");
  // Every input and output, checked once before anything runs: no output may replace an
  // input (the scene, the robot, the path file).
  os::CommandFiles files{scene_inputs(a.scene), {}, {}};
  for (const std::string& in : robot_inputs(a.robot)) files.inputs.push_back(in);
  if (!a.path.empty()) files.inputs.push_back(a.path);
  if (a.trajectory_given) files.outputs.push_back(a.trajectory);
  if (a.render_given)
    files.output_folders.push_back(
        {a.render_dir, a.video_given
                           ? std::vector<std::string>{"frames/*", "summary.png"}
                           : std::vector<std::string>{"frames/*", "summary.png", "run.mp4"}});
  if (a.video_given) files.outputs.push_back(a.video);
  os::check_outputs(files);
  harness::ObserverFactory observe;
  std::shared_ptr<sim::RunObserver> renderer;
#ifdef SNAV_WITH_RENDER
  // The render settings are checked before anything runs.
  if (!a.render_dir.empty() || !a.video.empty()) {
    render::RenderSettings r;
    r.frames_dir = a.render_dir.empty() ? "" : a.render_dir + "/frames";
    r.summary = a.render_dir.empty() ? "" : a.render_dir + "/summary.png";
    r.video = a.video.empty() && !a.render_dir.empty() ? a.render_dir + "/run.mp4" : a.video;
    r.camera = render::parse_camera(a.camera);
    parse_frame_size(a.size, r.width, r.height);
    r.fps = a.fps;
    r.png_every = a.png_every;
    r.validate();
    check_video(r.video);
    observe = [r, &renderer](const map::GlobalMap& m, const planner::Plan& plan) {
      renderer = std::make_shared<render::RunRenderer>(m, harness::plan_overlays(plan), r);
      return renderer;
    };
  }
#else
  if (!a.render_dir.empty() || !a.video.empty())
    throw std::invalid_argument(
        "this snav was built without the render library (SNAV_BUILD_RENDER=OFF)");
#endif
  harness::CaseRunner runner;
  const LoadedMap& lm = runner.scene(spec.scene);
  print_warnings(lm);
  const sim::RobotModel& robot = runner.robot(spec.robot);
  for (const std::string& w : robot.warnings) std::cerr << "warning: " << w << "\n";
  const harness::RunJobResult job = harness::run_case_job(runner, spec, observe);
  const harness::CaseRunner::Outcome& o = job.outcome;
  const sim::RunResult& result = o.run;
#ifdef SNAV_WITH_RENDER
  if (renderer)
    std::cerr << "render: " << static_cast<render::RunRenderer&>(*renderer).frames() << " frames"
              << (a.render_dir.empty() ? ""
                                       : " in " + a.render_dir +
                                             (a.video.empty() ? " (frames/, summary.png, run.mp4)"
                                                              : " (frames/, summary.png)"))
              << (a.video.empty() ? "" : ", video " + a.video) << "\n";
#endif
  if (a.trajectory_given) {
    os::write_file_atomic(a.trajectory, eval::trajectory_text(result, trajectory_format));
    std::cerr << "trajectory: " << result.trajectory.size() << " poses in " << a.trajectory << "\n";
  }
  const eval::CaseResult& r = job.result;
  const nlohmann::json j = r.to_json();
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("status %s%s%s\n", sim::to_string(result.status),
                result.message.empty() ? "" : ": ", result.message.c_str());
    std::printf(
        "planned %.3f m, driven %.3f m in %.2f s simulated; cross-track rms %.3f m, max %.3f m\n",
        result.planned_length, result.driven_length, result.sim_time, result.xte_rms,
        result.xte_max);
    std::printf(
        "min clearance %.3f m (footprint %.3f m), %d contact(s); planning %.3f s, simulation %.3f "
        "s (%.1fx real time)\n",
        result.min_clearance, result.footprint_radius, result.contacts, o.plan.total_seconds,
        result.wall_seconds, result.real_time_factor());
    if (r.metrics) {
      const eval::RunMetrics& m = *r.metrics;
      const auto num = [](const std::optional<double>& v) {
        char b[32];
        std::snprintf(b, sizeof b, "%.3f", v.value_or(0));
        return v ? std::string(b) : std::string("-");
      };
      std::printf(
          "BARN score %s (2 OT; %s at 4 OT), optimal time %s s; RMS jerk %.3f m/s^3, %.3f "
          "rad/s^3; curvature mean %.3f, max %.3f 1/m; closest approach %.3f m at t = %.2f s\n",
          num(m.barn_score).c_str(), num(m.barn_score_4ot).c_str(), num(m.optimal_time_s).c_str(),
          m.linear_jerk_rms, m.angular_jerk_rms, m.curvature_mean, m.curvature_max,
          m.closest_approach_m, m.closest_approach_time_s);
    }
    for (const nav::Detection& d : o.detections)
      std::printf("t = %.2f s: doorway %ld seen closed from %.2f m (%d of %d rays hit)\n", d.time,
                  static_cast<long>(d.doorway), d.distance, d.hits, d.considered);
    for (const nav::Replan& r : o.replans)
      std::printf(
          "t = %.2f s: replanned without doorway %ld: %s, %.2f m, %d subproblem(s) "
          "solved, %d reused, %.3f s\n",
          r.time, static_cast<long>(r.doorway), planner::to_string(r.status), r.length, r.solved,
          r.reused, r.wall_seconds);
  }
  return result.status == sim::RunStatus::Success ? kExitDone : kExitFailure;
}

}  // namespace

void add_run_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd =
      app.add_subcommand("run", "Plan with S-Nav, then drive the plan in MuJoCo with a URDF robot");
  add_scene_options(*cmd, a->scene);
  cmd->add_option("--from", a->from,
                  "Start: x,y, a room id or a room name (default with --path: its first waypoint)");
  cmd->add_option("--to", a->to,
                  "Goal: x,y, a room id or a room name (default with --path: its last waypoint)");
  cmd->add_option("--path", a->path,
                  "Drive this path instead of planning: waypoints as CSV (x,y) or JSON, or a Nav2 "
                  "Path echo (`ros2 topic echo --once /plan`)");
  CLI::Option* trajectory =
      cmd->add_option("--trajectory", a->trajectory,
                      "Write the run's trajectory: CSV t,x,y,yaw,v,omega,clearance (or TUM)");
  CLI::Option* trajectory_format =
      cmd->add_option("--trajectory-format", a->trajectory_format, "csv, or tum (for evo)")
          ->capture_default_str();
  cmd->add_option("--robot", a->robot, "URDF of a differential-drive robot")->capture_default_str();
  add_planner_options(*cmd, a->planner);
  cmd->add_option("--block-door", a->block, "Doorway ids cut from the semantic graph");
  cmd->add_option("--door", a->doors,
                  "Door event in the simulation (the planner is not told): ID:close@S, "
                  "ID:close~M (when the robot comes within M metres), ID:open@S, ID:open~M");
  cmd->add_flag("--no-replan", a->no_replan,
                "A blind robot: no lidar, no replanning (it drives into closed doors)");
  sets(cmd->add_option("--max-time", a->run.max_time, "Simulated seconds before Timeout"),
       {"run setting max_time"})
      ->capture_default_str();
  sets(cmd->add_option("--wall-limit", a->run.wall_clock_limit,
                       "Real seconds the simulation may take before it ends as Timeout"),
       {"run setting wall_clock_limit"})
      ->capture_default_str();
  cmd->add_option("--margin", a->margin, "Clearance planned beyond the robot's footprint, m")
      ->capture_default_str();
  sets(
      cmd->add_option("--max-speed", a->run.tracker.max_speed,
                      "Tracking speed limit, m/s (default: the robot's top speed, from its URDF or "
                      "its profile file, at most 0.5)"),
      {"tracker setting max_speed"});
  cmd->add_flag("--json", a->json, "Print the result as one JSON document on stdout");
  CLI::Option* render = cmd->add_option(
      "--render", a->render_dir, "Render the run: DIR/frames/*.png, DIR/summary.png, DIR/run.mp4");
  CLI::Option* video = cmd->add_option("--video", a->video, "MP4 of the run (H.264, yuv420p)");
  const std::vector<CLI::Option*> media = {
      cmd->add_option("--camera", a->camera, "top, follow or both")->capture_default_str(),
      cmd->add_option("--size", a->size, "Frame size WxH per camera")->capture_default_str(),
      cmd->add_option("--fps", a->fps, "Frames per simulated second")->capture_default_str(),
      cmd->add_option("--png-every", a->png_every, "Keep every k-th frame as PNG under --render")
          ->capture_default_str()};
  cmd->callback([=, &run] {
    a->trajectory_given = trajectory->count() > 0;
    a->trajectory_format_given = trajectory_format->count() > 0;
    a->render_given = render->count() > 0;
    a->video_given = video->count() > 0;
    a->media_options_given =
        std::any_of(media.begin(), media.end(), [](const CLI::Option* o) { return o->count(); });
    run = [a] { return run_run(*a); };
  });
}

}  // namespace snav::cli
