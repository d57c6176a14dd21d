#include "cli/import_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/exit_codes.h"
#include "snav/build_info.h"
#include "snav/building/building_import.h"
#include "snav/os/output_file.h"
#include "snav/sgraph/scene_writer.h"

namespace snav::cli {
namespace {

struct ImportArgs {
  std::string source, out, svg, kind, truth;
  building::ImportOptions options;
  // Settings both kinds share, bound once and copied into each kind's settings (unset: NaN).
  double min_room_area = std::nan(""), door_min = std::nan(""), door_max = std::nan("");
  bool keep_unreached = false;
  bool json = false;
};

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

int run_import(ImportArgs a) {
  if (!a.kind.empty()) a.options.kind = building::parse_source_kind(a.kind);
  a.options.truth = a.truth;
  building::ImportOptions& opt = a.options;
  if (!std::isnan(a.min_room_area))
    opt.walls.min_room_area = opt.rooms.min_room_area = a.min_room_area;
  if (!std::isnan(a.door_min)) opt.openings.min_width = opt.rooms.min_door_width = a.door_min;
  if (!std::isnan(a.door_max)) opt.openings.max_width = opt.rooms.max_door_width = a.door_max;
  opt.rooms.keep_unreached = opt.walls.keep_unreached = a.keep_unreached;
  // Every output is checked before anything is read: a refused run writes nothing.
  const std::string svg = a.svg.empty()
                              ? std::filesystem::path(a.out).replace_extension(".svg").string()
                              : a.svg;
  os::check_output_file(a.out);
  os::check_output_file(svg);
  std::vector<std::string> inputs = {a.source};
  if (!a.truth.empty()) inputs.push_back(a.truth);
  os::check_distinct_outputs({a.out, svg}, inputs);
  const building::ImportOutcome o = building::import_building(a.source, a.options);
  const std::string comment = "Imported from " + a.source + " (" +
                              building::to_string(o.result.kind) + ") by snav import " + kVersion;
  os::write_file_atomic(a.out, sgraph::scene_to_yaml(o.result.scene, comment));
  os::write_file_atomic(svg, o.svg);
  if (a.json) {
    nlohmann::json j = building::to_json(o);
    j["scene"] = a.out;
    j["svg"] = svg;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << building::import_summary(o.result);
    if (o.score)
      std::cout << "segmentation against " << a.truth << ": precision " << fixed(o.score->precision)
                << ", recall " << fixed(o.score->recall) << ", MCC " << fixed(o.score->mcc)
                << " (" << o.score->segmented_rooms << " rooms found, " << o.score->truth_rooms
                << " in the truth)\n";
  }
  std::cerr << "wrote " << a.out << " and " << svg << "\n";
  return kExitDone;
}

}  // namespace

void add_import_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Turn a BIM walls JSON, an iS-Graphs CSV or an occupancy map into a scene");
  cmd->add_option("source", args->source,
                  "BIM walls .json, iS-Graphs .csv, or map_server .yaml (with its image)")
      ->required();
  cmd->add_option("-o,--out", args->out, "Scene file to write")->required();
  cmd->add_option("--kind", args->kind,
                  "bim-json, is-graphs-csv or occupancy (default: from the file's extension)");
  cmd->add_option("--svg", args->svg, "Drawing of the import over its source (default: SCENE.svg)");
  cmd->add_option("--truth", args->truth,
                  "Occupancy maps: a label image of the true rooms, to score the segmentation");
  cmd->add_flag("--json", args->json, "Print what was found as one JSON document on stdout");
  building::ImportOptions& o = args->options;
  cmd->add_option("--min-room-area", args->min_room_area,
                  "Smaller regions are no room, m^2 (both kinds; default 1)");
  cmd->add_option("--max-room-area", o.rooms.max_room_area,
                  "Occupancy maps: rooms above this are kept with a note, m^2")
      ->capture_default_str();
  cmd->add_option("--door-min", args->door_min,
                  "Narrower openings are no doorway, m (default 0.5 maps, 0.6 walls)");
  cmd->add_option("--door-max", args->door_max,
                  "Wider openings join rooms into one (maps) or stay open (walls), m (default 2)");
  cmd->add_option("--wall-thickness", o.walls.pairing.default_thickness,
                  "Walls: the thickness behind a face with no other face, m")
      ->capture_default_str();
  cmd->add_flag("--keep-unreached", args->keep_unreached,
                "Keep rooms no doorway reaches (both kinds)");
  cmd->add_flag("--keep-open", o.walls.keep_open, "Walls: keep regions open to the outside");
  cmd->callback([args, &run] { run = [args] { return run_import(*args); }; });
}

}  // namespace snav::cli
