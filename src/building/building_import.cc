#include "snav/building/building_import.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "snav/building/bim_walls.h"
#include "snav/building/occupancy_import.h"
#include "snav/building/occupancy_map.h"
#include "snav/building/wall_pairing.h"
#include "snav/map/global_map.h"
#include "snav/os/input_file.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/scene_loader.h"
#include "snav/sgraph/scene_writer.h"

namespace snav::building {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

using LabelPoints = std::map<sgraph::Id, map::Point>;

ImportOutcome import_walls(const std::string& path, const ImportOptions& o,
                           std::vector<Element>& elements) {
  bool is_csv = false;
  elements = read_wall_plan(path, &is_csv);
  // The work grows with the elements: the budget is checked before any of it.
  if (static_cast<long long>(elements.size()) > o.max_elements)
    throw sgraph::SceneError({path, 0}, "",
                             "the plan has " + std::to_string(elements.size()) +
                                 " elements, above the import's budget of " +
                                 std::to_string(o.max_elements) + " elements",
                             "import the plan floor by floor, or raise the budget (snav import "
                             "--max-elements " +
                                 std::to_string(elements.size()) + ")");
  const bool has_doors = std::any_of(elements.begin(), elements.end(), [](const Element& e) {
    return e.type == Element::Type::Door;
  });
  if (!has_doors) {
    // No doors (an iS-Graphs CSV): the walls stop either side of each opening.
    const PairedWalls paired = pair_faces(elements, o.walls.pairing);
    elements = paired.walls;
    const std::vector<Element> gaps = doors_in_gaps(elements, o.openings);
    elements.insert(elements.end(), gaps.begin(), gaps.end());
  }
  ImportOutcome out;
  out.result = import_wall_plan(elements, o.walls,
                                is_csv ? SourceKind::IsGraphsCsv : SourceKind::BimJson, path);
  if (!has_doors)
    out.result.notes.push_back(
        "the file has no doors: " + std::to_string(out.result.scene.doorways.size()) +
        " doorways are gaps of a door's width in its walls");
  return out;
}

ImportOutcome import_map(const std::string& path, const ImportOptions& o, OccupancyMap& grid) {
  grid = load_occupancy_map(path, o.max_cells);
  const Segmentation seg = segment_rooms(grid, o.rooms);
  ImportOutcome out;
  out.result = import_segmentation(grid, seg, o.rooms);
  out.result.source = path;
  if (!o.truth.empty()) out.score = score_segmentation(seg.labels, load_label_image(o.truth, grid));
  return out;
}

// The scene as `snav map` reads it: loaded back from its text and built into a map. The
// text, not the scene in memory, is what the user gets.
map::GlobalMap checked_map(const std::string& path, const std::string& text) {
  const std::string fix =
      "check the source around that element (a map's origin and resolution, a plan's "
      "coordinates); the import settings (door widths, the smallest room) may need changing";
  try {
    const sgraph::LoadedScene loaded = sgraph::parse_scene(text, path);
    return map::GlobalMap::build(loaded.scene);
  } catch (const sgraph::SceneError& e) {
    throw sgraph::SceneError({path, 0}, e.element(),
                             "the imported building does not make a map: " + e.reason(), fix);
  } catch (const std::invalid_argument& e) {
    throw sgraph::SceneError(
        {path, 0}, "", std::string("the imported building does not make a map: ") + e.what(), fix);
  }
}

std::string mib(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  return buf;
}

// `snav map` refuses a scene file above the input limit before reading it: a scene that big
// is refused here, before the cost of building its map.
void check_scene_size(const std::string& path, const std::string& text, SourceKind kind,
                      const ImportResult& result) {
  const std::size_t limit = os::input_limit();
  if (text.size() <= limit) return;
  std::size_t corners = 0, holes = 0;
  for (const sgraph::Room& r : result.scene.rooms) {
    corners += r.contour.size();
    holes += r.holes.size();
    for (const auto& h : r.holes) corners += h.size();
  }
  const std::string what = "the imported scene would be " + mib(text.size()) + " (" +
                           std::to_string(result.scene.rooms.size()) + " rooms, " +
                           std::to_string(holes) + " holes, " + std::to_string(corners) +
                           " corners), above the " + mib(limit) +
                           " a scene file may be for snav map to load it";
  const std::string fix =
      kind == SourceKind::Occupancy
          ? "clear the map's speckle noise (isolated occupied or free cells) or import it in "
            "parts; or raise the limit for import and map alike (SNAV_MAX_INPUT_MB)"
          : "import the plan floor by floor; or raise the limit for import and map alike "
            "(SNAV_MAX_INPUT_MB)";
  throw sgraph::SceneError({path, 0}, "", what, fix);
}

}  // namespace

void ImportOptions::validate(SourceKind k) const {
  if (!(max_cells >= 1 && max_cells <= kMaxCells))
    throw std::invalid_argument("the budget of cells must be in [1, " + std::to_string(kMaxCells) +
                                "]");
  if (!(max_elements >= 1 && max_elements <= kMaxElements))
    throw std::invalid_argument("the budget of elements must be in [1, " +
                                std::to_string(kMaxElements) + "]");
  if (k == SourceKind::Occupancy) {
    rooms.validate();
  } else {
    walls.validate();
    openings.validate();
  }
}

SourceKind kind_of(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".json") return SourceKind::BimJson;
  if (ext == ".csv") return SourceKind::IsGraphsCsv;
  if (ext == ".yaml" || ext == ".yml") return SourceKind::Occupancy;
  throw sgraph::SceneError({path, 0}, "", "cannot tell the kind of building source from its name",
                           "give a BIM walls .json, an iS-Graphs .csv or a map_server .yaml, "
                           "or say which with --kind");
}

SourceKind parse_source_kind(const std::string& name) {
  for (SourceKind k : {SourceKind::BimJson, SourceKind::IsGraphsCsv, SourceKind::Occupancy})
    if (name == to_string(k)) return k;
  throw std::invalid_argument("unknown source kind '" + name +
                              "': use bim-json, is-graphs-csv or occupancy");
}

ImportOutcome import_building(const std::string& path, const ImportOptions& options) {
  const SourceKind kind = options.kind ? *options.kind : kind_of(path);
  options.validate(kind);
  if (!options.truth.empty() && kind != SourceKind::Occupancy)
    throw std::invalid_argument("a truth (--truth) scores an occupancy map's rooms only");
  std::vector<Element> elements;
  OccupancyMap grid;
  ImportOutcome out = kind == SourceKind::Occupancy ? import_map(path, options, grid)
                                                    : import_walls(path, options, elements);
  if (out.result.scene.rooms.empty())
    throw sgraph::SceneError({path, 0}, "", "no room was found in it",
                             "check the source (walls that enclose rooms, free space in the map) "
                             "and the import settings (the smallest room's area)");
  out.result.scene.source = path;
  out.scene_yaml = sgraph::scene_to_yaml(
      out.result.scene,
      "Imported from " + path + " (" + to_string(out.result.kind) + ") by " + options.producer);
  check_scene_size(path, out.scene_yaml, kind, out.result);
  const map::GlobalMap built = checked_map(path, out.scene_yaml);
  LabelPoints label_at;
  for (const map::RoomContour& room : built.rooms()) label_at[room.id] = room.center;
  out.svg = kind == SourceKind::Occupancy ? occupancy_import_svg(out.result, grid, label_at)
                                          : wall_plan_svg(out.result, elements, label_at);
  return out;
}

nlohmann::json to_json(const ImportOutcome& o) {
  nlohmann::json j = to_json(o.result);
  if (o.score)
    j["score"] = {{"precision", o.score->precision},
                  {"recall", o.score->recall},
                  {"mcc", o.score->mcc},
                  {"truth_rooms", o.score->truth_rooms},
                  {"segmented_rooms", o.score->segmented_rooms}};
  return j;
}

}  // namespace snav::building
