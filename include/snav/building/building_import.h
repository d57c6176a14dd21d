// One entry point for every building source: the reader picked by the file's kind, the
// import, its drawing over the source, and for an occupancy map the segmentation's score
// against a truth when one is given. What `snav import` runs.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "snav/building/import_result.h"
#include "snav/building/occupancy_map.h"
#include "snav/building/room_segmentation.h"
#include "snav/building/segmentation_score.h"
#include "snav/building/wall_openings.h"
#include "snav/building/wall_plan_import.h"

namespace snav::building {

/// An import's default budget of wall plan elements (walls, doors, faces): about twice the
/// largest plan measured (BENCHMARKS.md).
inline constexpr long long kDefaultMaxElements = 20'000;
/// No budget of elements goes beyond this.
inline constexpr long long kMaxElements = 1'000'000;

struct ImportOptions {
  std::optional<SourceKind> kind;  // nullopt: by the file's extension (for a wall plan, JSON
                                   // or CSV is then told by its content)
  WallPlanSettings walls;          // BIM walls JSON and iS-Graphs CSV
  OpeningSettings openings;        // doorways a plan without doors shows as gaps
  SegmentationSettings rooms;      // occupancy maps
  std::string truth;               // occupancy maps: a label image to score the rooms against
  // Budgets, refused (with the limit) before the work starts: cells of an occupancy map
  // (read from its image's header), elements of a wall plan.
  long long max_cells = kDefaultMaxCells;
  long long max_elements = kDefaultMaxElements;
  std::string producer = "snav import";  // names the writer in the scene's first comment
  /// The settings a source of kind `k` uses; throws std::invalid_argument naming the setting.
  void validate(SourceKind k) const;
};

struct ImportOutcome {
  ImportResult result;
  std::string scene_yaml;                  // the scene as written: loaded back and built
                                           // into a map as `snav map` does, before it is
                                           // returned
  std::string svg;                         // the import drawn over its source
  std::optional<SegmentationScore> score;  // when a truth was given
};

/// The kind a file's name says: .json a BIM walls JSON, .csv an iS-Graphs CSV, .yaml or
/// .yml a map_server map. Throws sgraph::SceneError for any other name.
SourceKind kind_of(const std::string& path);
/// "bim-json", "is-graphs-csv" or "occupancy"; throws std::invalid_argument otherwise.
SourceKind parse_source_kind(const std::string& name);

/// Imports `path`. The scene it returns, as `scene_yaml`, loads and builds into a
/// map::GlobalMap as `snav map` loads it (checked: a scene that does not is refused, naming
/// the reason). Throws sgraph::SceneError for a source it refuses (one over a budget
/// included), std::invalid_argument for bad options.
ImportOutcome import_building(const std::string& path, const ImportOptions& options);

/// The result's JSON (import_result.h) with the score, when there is one.
nlohmann::json to_json(const ImportOutcome& o);

}  // namespace snav::building
