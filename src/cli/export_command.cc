#include "cli/export_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "snav/building/building_export.h"
#include "snav/building/sgraphs_echo_export.h"
#include "snav/os/output_file.h"

namespace snav::cli {
namespace {

struct ExportArgs {
  SceneOptions scene;
  std::string format, out, doorways_out, labels;
  building::OccupancyExport occupancy;
  bool resolution_given = false, padding_given = false, labels_given = false,
       doorways_out_given = false;
  bool json = false;
};

std::string sibling(const std::string& path, const std::string& suffix) {
  std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

int run_export(const ExportArgs& a) {
  if (a.format != "sgraphs-echo" && a.format != "occupancy")
    throw std::invalid_argument("--format " + a.format + ": use sgraphs-echo or occupancy");
  const bool echo = a.format == "sgraphs-echo";
  if (echo && (a.labels_given || a.resolution_given || a.padding_given))
    throw std::invalid_argument("--labels, --resolution and --padding are for --format occupancy");
  if (!echo && a.doorways_out_given)
    throw std::invalid_argument("--doorways-out is for --format sgraphs-echo");
  if (!echo) a.occupancy.validate();
  // Every output checked before the scene is read: a refused run writes nothing.
  const std::string second =
      echo ? (a.doorways_out_given ? a.doorways_out : sibling(a.out, "_doorways.yaml"))
           : sibling(a.out, ".pgm");
  os::CommandFiles files{scene_inputs(a.scene), {a.out, second}, {}};
  if (a.labels_given) files.outputs.push_back(a.labels);
  os::check_outputs(files);
  const LoadedMap lm = load_scene_map(a.scene);
  std::vector<std::string> written = {a.out, second}, notes;
  // Every file or none: a second output that cannot be written leaves no first behind.
  std::vector<std::pair<std::string, std::string>> contents;
  if (echo) {
    building::SgraphsEcho e = building::export_sgraphs_echo(lm.loaded.scene);
    contents = {{a.out, std::move(e.rooms_yaml)}, {second, std::move(e.doorways_yaml)}};
    notes = e.notes;
    os::write_files_atomic(contents);
  } else {
    const building::OccupancyMap grid = building::occupancy_of(lm.map, a.occupancy);
    contents = building::occupancy_map_files(grid, a.out);
    if (a.labels_given) {
      contents.emplace_back(a.labels, building::label_png(lm.map, grid));
      written.push_back(a.labels);
    }
    os::write_files_atomic(contents);
    notes.push_back(std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                    " cells at " + std::to_string(grid.resolution) + " m");
  }
  if (a.json) {
    std::cout << nlohmann::json{{"format", a.format}, {"written", written}, {"notes", notes}}.dump(
                     2)
              << "\n";
  } else {
    for (const std::string& n : notes) std::cerr << "note: " << n << "\n";
  }
  for (const std::string& w : written) std::cerr << "wrote " << w << "\n";
  return kExitDone;
}

}  // namespace

void add_export_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write a scene as S-Graphs' RoomsData or as a map_server occupancy map");
  add_scene_options(*cmd, args->scene);
  cmd->add_option("--format", args->format, "sgraphs-echo or occupancy")->required();
  cmd->add_option("-o,--out", args->out,
                  "Rooms file (sgraphs-echo) or map YAML (occupancy; its PGM goes beside it)")
      ->required();
  cmd->add_option("--doorways-out", args->doorways_out,
                  "sgraphs-echo: the doorways file (default: OUT's name + _doorways.yaml)");
  CLI::Option* res =
      cmd->add_option("--resolution", args->occupancy.resolution, "occupancy: metres per cell")
          ->capture_default_str();
  CLI::Option* pad = cmd->add_option("--padding", args->occupancy.padding,
                                     "occupancy: metres of occupied cells around the building")
                         ->capture_default_str();
  CLI::Option* labels = cmd->add_option(
      "--labels", args->labels,
      "occupancy: also write the rooms as a label image (PNG), the truth for --truth");
  cmd->add_flag("--json", args->json, "Print what was written as one JSON document on stdout");
  CLI::Option* doorways_out = cmd->get_option("--doorways-out");
  cmd->callback([args, res, pad, labels, doorways_out, &run] {
    args->labels_given = labels->count() > 0;
    args->doorways_out_given = doorways_out->count() > 0;
    args->resolution_given = res->count() > 0;
    args->padding_given = pad->count() > 0;
    run = [args] { return run_export(*args); };
  });
}

}  // namespace snav::cli
