#include "cli/import_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "cli/exit_codes.h"
#include "cli/setting_flags.h"
#include "snav/build_info.h"
#include "snav/building/building_import.h"
#include "snav/os/output_file.h"
#include "snav/sgraph/scene_writer.h"

namespace snav::cli {
namespace {

struct ImportArgs {
  std::string source, out, svg, kind, truth;
  building::ImportOptions options;
  // Settings both kinds share, bound once and copied into each kind's settings when given.
  double min_room_area = 0, door_min = 0, door_max = 0;
  bool keep_unreached = false;
  bool json = false;
  std::set<std::string> given;  // the options on the command line
};

// Options that only one kind of source reads: given for the other, they would do nothing.
const std::set<std::string> kMapOnly = {"--max-room-area", "--truth", "--max-cells"};
const std::set<std::string> kWallsOnly = {"--wall-thickness", "--keep-open", "--max-elements"};

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

int run_import(ImportArgs a) {
  if (!a.kind.empty()) a.options.kind = building::parse_source_kind(a.kind);
  const building::SourceKind kind = a.options.kind ? *a.options.kind : building::kind_of(a.source);
  const bool is_map = kind == building::SourceKind::Occupancy;
  for (const std::string& name : a.given)
    if ((is_map && kWallsOnly.count(name)) || (!is_map && kMapOnly.count(name)))
      throw std::invalid_argument(
          name + " is for " +
          (is_map ? "wall plans (BIM walls JSON, iS-Graphs CSV)" : "occupancy maps") + "; " +
          a.source + " is " + building::to_string(kind));
  if (a.given.count("--svg") && a.svg.empty())
    throw std::invalid_argument(
        "--svg is empty: give the drawing's file name (fix: --svg FILE.svg, or drop --svg for "
        "SCENE.svg)");
  if (a.given.count("--truth") && a.truth.empty())
    throw std::invalid_argument("--truth is empty: give the label image of the true rooms");
  a.options.truth = a.truth;
  building::ImportOptions& opt = a.options;
  opt.producer = std::string("snav import ") + kVersion;
  // Given options are checked by the settings' own validation (NaN included).
  if (a.given.count("--min-room-area"))
    opt.walls.min_room_area = opt.rooms.min_room_area = a.min_room_area;
  if (a.given.count("--door-min")) opt.openings.min_width = opt.rooms.min_door_width = a.door_min;
  if (a.given.count("--door-max")) opt.openings.max_width = opt.rooms.max_door_width = a.door_max;
  opt.rooms.keep_unreached = opt.walls.keep_unreached = a.keep_unreached;
  // Every output is checked before anything is read: a refused run writes nothing.
  const std::string svg =
      a.svg.empty() ? std::filesystem::path(a.out).replace_extension(".svg").string() : a.svg;
  // The files a source names (a map's image) are checked again as they are written: an
  // output may replace no file the import read.
  os::CommandFiles files{{a.source}, {a.out, svg}, {}};
  if (!a.truth.empty()) files.inputs.push_back(a.truth);
  os::check_outputs(files);
  const building::ImportOutcome o = building::import_building(a.source, a.options);
  os::write_files_atomic({{a.out, o.scene_yaml}, {svg, o.svg}});
  if (a.json) {
    nlohmann::json j = building::to_json(o);
    j["scene"] = a.out;
    j["svg"] = svg;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << building::import_summary(o.result);
    if (o.score)
      std::cout << "segmentation against " << a.truth << ": precision " << fixed(o.score->precision)
                << ", recall " << fixed(o.score->recall) << ", MCC " << fixed(o.score->mcc) << " ("
                << o.score->segmented_rooms << " rooms found, " << o.score->truth_rooms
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
  sets(cmd->add_option("--min-room-area", args->min_room_area,
                       "Smaller regions are no room, m^2 (both kinds; default 1)"),
       {"wall plan setting min_room_area", "segmentation setting min_room_area"});
  sets(cmd->add_option("--max-room-area", o.rooms.max_room_area,
                       "Occupancy maps: rooms above this are kept with a note, m^2"),
       {"segmentation setting max_room_area"})
      ->capture_default_str();
  sets(cmd->add_option("--door-min", args->door_min,
                       "Narrower openings are no doorway, m (default 0.5 maps, 0.6 walls)"),
       {"opening setting min_width", "segmentation setting min_door_width"});
  sets(cmd->add_option(
           "--door-max", args->door_max,
           "Wider openings join rooms into one (maps) or stay open (walls), m (default 2)"),
       {"opening setting max_width", "segmentation setting max_door_width"});
  sets(cmd->add_option("--wall-thickness", o.walls.pairing.default_thickness,
                       "Walls: the thickness behind a face with no other face, m"),
       {"pairing setting default_thickness"})
      ->capture_default_str();
  cmd->add_flag("--keep-unreached", args->keep_unreached,
                "Keep rooms no doorway reaches (both kinds)");
  cmd->add_flag("--keep-open", o.walls.keep_open, "Walls: keep regions open to the outside");
  sets(
      cmd->add_option("--max-cells", o.max_cells,
                      "Occupancy maps: refuse an image of more cells (read from its header first)"),
      {"the budget of cells"})
      ->capture_default_str();
  sets(cmd->add_option("--max-elements", o.max_elements,
                       "Walls: refuse a plan of more elements (walls, doors, faces)"),
       {"the budget of elements"})
      ->capture_default_str();
  cmd->callback([args, cmd, &run] {
    for (const CLI::Option* opt : cmd->get_options())
      if (opt->count() > 0 && !opt->get_lnames().empty())
        args->given.insert("--" + opt->get_lnames()[0]);
    run = [args] { return run_import(*args); };
  });
}

}  // namespace snav::cli
