// An occupancy grid as ROS map_server reads and writes it: a YAML of settings next to an
// image. Loaded strictly (every refusal a SceneError naming the file, the key and the fix),
// written back as PGM + YAML, and made from a global map (the free space rasterised).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "snav/map/geometry.h"
#include "snav/map/global_map.h"

namespace snav::building {

/// Cell values, as in nav_msgs/OccupancyGrid: 1..99 are scaled occupancies (scale mode).
inline constexpr std::int8_t kUnknown = -1, kFree = 0, kOccupied = 100;

/// An import's default budget of cells: a 5,000 x 5,000 map (a 250 m square at 5 cm).
inline constexpr long long kDefaultMaxCells = 25'000'000;
/// No budget goes beyond this: a map of more cells is a mistake (a 1 km square at 5 cm).
inline constexpr long long kMaxCells = 400'000'000;
/// About the peak memory an occupancy import takes a cell, for the budget's message.
inline constexpr int kBytesPerCell = 40;

/// A grid. Cell (x, y) is column x from the left and row y from the BOTTOM (row 0 is the
/// image's last row), stored row-major: cells[y * width + x]. Its lower-left corner lies at
/// `origin` in the map frame and the grid is turned by `yaw` about it, so that the centre of
/// cell (x, y) is origin + R(yaw) * ((x + 0.5) r, (y + 0.5) r) for resolution r.
struct OccupancyMap {
  int width = 0, height = 0;
  double resolution = 0.05;  // metres per cell
  double origin_x = 0, origin_y = 0, origin_yaw = 0;
  std::vector<std::int8_t> cells;
  std::string source;  // the YAML it was read from (empty when made)

  std::int8_t at(int x, int y) const { return cells[static_cast<std::size_t>(y) * width + x]; }
  bool free(int x, int y) const { return at(x, y) == kFree; }
  /// Map-frame point of grid coordinates (gx, gy), in cells from the lower-left corner
  /// (cell centres at +0.5).
  map::Point to_world(double gx, double gy) const;
  /// Grid coordinates (cells, fractional) of a map-frame point; the inverse of to_world.
  map::Point to_grid(const map::Point& p) const;
};

/// Labels on the cells of an occupancy map (same size and order): 0 is "no room".
struct LabelGrid {
  int width = 0, height = 0;
  std::vector<int> cells;

  LabelGrid() = default;
  LabelGrid(int w, int h) : width(w), height(h), cells(static_cast<std::size_t>(w) * h, 0) {}
  int& at(int x, int y) { return cells[static_cast<std::size_t>(y) * width + x]; }
  int at(int x, int y) const { return cells[static_cast<std::size_t>(y) * width + x]; }
};

/// Reads a map_server map: the YAML (`image`, `resolution`, `origin` [x, y, yaw], `negate`,
/// `occupied_thresh`, `free_thresh`, optional `mode` trinary|scale|raw) and its image
/// (PGM P5 or P2, PNG, BMP, ... relative to the YAML). Throws sgraph::SceneError naming the
/// file and key, with the fix, for a missing or unknown key, a YAML that is not a map, an
/// image that is missing, does not decode or is cut short, a resolution that is not positive,
/// thresholds outside [0, 1] or free >= occupied, a map with no free cell, and an image of
/// more than `max_cells` cells (read from its header, before any pixel is decoded). PGM
/// samples are scaled from 0..maxval to 0..255, as map_server reads them.
OccupancyMap load_occupancy_map(const std::string& yaml_path,
                                long long max_cells = kDefaultMaxCells);

/// The files of `map` saved as `yaml_path`: the image next to it (same stem, .pgm, P5):
/// trinary, free 254, occupied 0, unknown 205; a scaled cell as its grey level), then the
/// YAML; each as (path, contents).
std::vector<std::pair<std::string, std::string>> occupancy_map_files(const OccupancyMap& map,
                                                                     const std::string& yaml_path);
/// Writes occupancy_map_files(), both or neither; throws os::OutputError when one cannot be.
void write_occupancy_map(const OccupancyMap& map, const std::string& yaml_path);

/// The map's free space as a grid (yaw 0): a cell whose centre is in the free space is free
/// (open doorways included; closed ones are not free space), every other cell occupied.
/// The grid covers the free space's bounds plus `padding` metres on each side.
/// Throws std::invalid_argument for a resolution that is not positive or a negative padding.
OccupancyMap rasterize_map(const map::GlobalMap& map, double resolution, double padding);

}  // namespace snav::building
