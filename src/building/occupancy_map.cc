#include "snav/building/occupancy_map.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "building/image_file.h"
#include "building/polygon_raster.h"
#include "snav/os/input_file.h"
#include "snav/os/output_file.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/yaml_document.h"

namespace snav::building {
namespace {

using sgraph::SceneError;
using sgraph::YamlDocument;

// The keys map_server (ROS 1 and nav2) reads; `mode` alone is optional.
const std::vector<std::string> kMapKeys = {"image",           "resolution",  "origin", "negate",
                                           "occupied_thresh", "free_thresh", "mode"};

// Images are dense (a byte a pixel), unlike YAML whose parse costs ~80 bytes a byte: they
// may be this many times the input limit.
constexpr std::size_t kImageLimitFactor = 16;

constexpr const char* kWhatAMapIs =
    "give a map_server map YAML: a map of `image`, `resolution`, `origin`, `negate`, "
    "`occupied_thresh`, `free_thresh` and optionally `mode`";

enum class Mode { Trinary, Scale, Raw };

std::string shortest(double v) {
  char buf[40];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

double read_threshold(const YamlDocument& doc, const YAML::Node& root, const std::string& key) {
  const double v = sgraph::read_number(doc, root, key, "occupancy map");
  if (v < 0 || v > 1)
    throw SceneError(doc.where(root[key]), "occupancy map",
                     "`" + key + "` = " + root[key].Scalar() + " is outside [0, 1]",
                     "give `" + key + "` as a probability, e.g. 0.65 (occupied) or 0.196 (free)");
  return v;
}

}  // namespace

map::Point OccupancyMap::to_world(double gx, double gy) const {
  const double c = std::cos(origin_yaw), s = std::sin(origin_yaw);
  const double lx = gx * resolution, ly = gy * resolution;
  return {origin_x + c * lx - s * ly, origin_y + s * lx + c * ly};
}

map::Point OccupancyMap::to_grid(const map::Point& p) const {
  const double c = std::cos(origin_yaw), s = std::sin(origin_yaw);
  const double dx = p.x() - origin_x, dy = p.y() - origin_y;
  return {(c * dx + s * dy) / resolution, (-s * dx + c * dy) / resolution};
}

OccupancyMap load_occupancy_map(const std::string& yaml_path, long long max_cells) {
  if (!(max_cells >= 1 && max_cells <= kMaxCells))
    throw std::invalid_argument("the budget of cells must be in [1, " + std::to_string(kMaxCells) +
                                "] (got " + std::to_string(max_cells) + ")");
  YamlDocument doc;
  try {
    doc = sgraph::read_last_document(yaml_path);
  } catch (const SceneError& e) {
    throw SceneError(e.where(), "occupancy map", e.reason(), kWhatAMapIs);
  }
  const YAML::Node& root = doc.root;
  if (!root.IsMap())
    throw SceneError(doc.where(root), "occupancy map",
                     "this is not a map_server map YAML (expected a map of keys)", kWhatAMapIs);
  if ((root["rooms"] || root["nodes"]) && !root["image"])
    throw SceneError(doc.where(root), "occupancy map",
                     "this is a scene (rooms or a scene graph), not a map_server map YAML",
                     "load a scene with the scene commands (map, plan, run); import a map_server "
                     "map here");
  sgraph::check_keys(doc, root, "occupancy map", kMapKeys);
  for (const std::string& key : kMapKeys)
    if (key != "mode" && !root[key])
      throw SceneError(doc.where(root), "occupancy map", "missing key `" + key + "`",
                       "add `" + key + ":` (map_server requires it)");

  OccupancyMap m;
  m.source = yaml_path;
  m.resolution = sgraph::read_number(doc, root, "resolution", "occupancy map");
  if (!(m.resolution > 0))
    throw SceneError(doc.where(root["resolution"]), "occupancy map",
                     "`resolution` = " + root["resolution"].Scalar() + " is not positive",
                     "give the size of one pixel in metres, e.g. 0.05");
  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() != 3)
    throw SceneError(
        doc.where(origin), "occupancy map", "`origin` is not a list [x, y, yaw]",
        "write `origin: [x, y, yaw]` (metres, metres, radians) of the lower-left pixel");
  double o[3];
  for (int k = 0; k < 3; ++k) {
    YAML::Node pair(YAML::NodeType::Map);
    pair["v"] = origin[k];
    o[k] = sgraph::read_number(doc, pair, "v", "occupancy map `origin`");
  }
  m.origin_x = o[0];
  m.origin_y = o[1];
  m.origin_yaw = o[2];

  const double negate = sgraph::read_number(doc, root, "negate", "occupancy map");
  if (negate != 0 && negate != 1)
    throw SceneError(doc.where(root["negate"]), "occupancy map",
                     "`negate` = " + root["negate"].Scalar() + " is neither 0 nor 1",
                     "write `negate: 0` (white is free) or `negate: 1` (white is occupied)");
  const double occ = read_threshold(doc, root, "occupied_thresh");
  const double fre = read_threshold(doc, root, "free_thresh");
  if (fre >= occ)
    throw SceneError(doc.where(root["free_thresh"]), "occupancy map",
                     "`free_thresh` (" + shortest(fre) + ") is not below `occupied_thresh` (" +
                         shortest(occ) + ")",
                     "make free_thresh < occupied_thresh, e.g. 0.196 and 0.65");
  Mode mode = Mode::Trinary;
  const std::string mode_name =
      sgraph::read_string_or(doc, root, "mode", "occupancy map", "trinary");
  if (mode_name == "scale") {
    mode = Mode::Scale;
  } else if (mode_name == "raw") {
    mode = Mode::Raw;
  } else if (mode_name != "trinary") {
    throw SceneError(doc.where(root["mode"]), "occupancy map", "unknown `mode` `" + mode_name + "`",
                     "write `mode: trinary`, `mode: scale` or `mode: raw`");
  }

  const std::string image_name = sgraph::read_string_or(doc, root, "image", "occupancy map", "");
  const sgraph::SourceLocation image_at = doc.where(root["image"]);
  if (image_name.empty())
    throw SceneError(image_at, "occupancy map", "`image` is empty",
                     "name the map's image file, relative to this YAML");
  const std::string image_path =
      image_name[0] == '/' ? image_name : directory_of(yaml_path) + image_name;
  std::string bytes;
  try {
    bytes = os::read_input_file(image_path, "map image", kImageLimitFactor * os::input_limit());
  } catch (const os::InputFileError& e) {
    // The reader's own fix is about any file; this one says where the image should be.
    const std::string reason = e.reason().substr(0, e.reason().find(" (fix:"));
    throw SceneError(image_at, "occupancy map `image`", image_path + ": " + reason,
                     "put the image next to the YAML or correct the `image` path (relative to "
                     "the YAML's folder)");
  }
  // The size from the header first: a small file can claim a huge image.
  std::string why;
  int width = 0, height = 0;
  if (!image_size(bytes, width, height, why))
    throw SceneError(image_at, "occupancy map `image`", image_path + ": it " + why,
                     "give a PGM (P5 or P2), PNG or BMP image, as map_saver writes");
  const long long cells = static_cast<long long>(width) * height;
  if (cells > max_cells)
    throw SceneError(
        image_at, "occupancy map `image`",
        image_path + ": it is " + std::to_string(width) + " x " + std::to_string(height) + " = " +
            std::to_string(cells) + " cells, above the import's budget of " +
            std::to_string(max_cells) + " cells",
        "give a coarser or cropped map, or raise the budget (snav import --max-cells " +
            std::to_string(cells) + "; about " + std::to_string(kBytesPerCell) +
            " bytes of memory a cell)");
  // Every corner of the map must be a coordinate a scene may hold.
  m.width = width;
  m.height = height;
  for (const auto& [gx, gy] : {std::pair{0, 0}, {width, 0}, {0, height}, {width, height}}) {
    const map::Point p = m.to_world(gx, gy);
    if (!(std::abs(p.x()) <= sgraph::kMaxCoordinate && std::abs(p.y()) <= sgraph::kMaxCoordinate)) {
      char at[96];
      std::snprintf(at, sizeof at, "(%.2f, %.2f)", p.x(), p.y());
      const std::string limit = std::to_string(static_cast<long long>(sgraph::kMaxCoordinate));
      throw SceneError(doc.where(root["origin"]), "occupancy map",
                       "the map's corner at grid (" + std::to_string(gx) + ", " +
                           std::to_string(gy) + ") lies at " + at + " m, beyond the " + limit +
                           " m a scene may reach",
                       "give `origin` (metres) and `resolution` (metres per pixel) so that the "
                       "map lies within " +
                           limit + " m of the origin");
    }
  }
  Image img;
  if (!decode_image(bytes, max_cells, img, why))
    throw SceneError(image_at, "occupancy map `image`", image_path + ": it " + why,
                     "give a PGM (P5 or P2), PNG or BMP image, as map_saver writes");
  std::string().swap(bytes);

  // Each grey level's cell, once: a pixel's occupancy is (255 - value) / 255.
  std::int8_t cell_of[256];
  for (int g = 0; g < 256; ++g) {
    const int v = negate != 0 ? 255 - g : g;
    std::int8_t cell = kUnknown;
    if (mode == Mode::Raw) {
      if (v <= 100) cell = static_cast<std::int8_t>(v);
    } else {
      const double p = (255.0 - v) / 255.0;
      if (p > occ) {
        cell = kOccupied;
      } else if (p < fre) {
        cell = kFree;
      } else if (mode == Mode::Scale) {
        cell = static_cast<std::int8_t>(
            std::clamp(std::lround(99.0 * (p - fre) / (occ - fre)), 1L, 99L));
      }
    }
    cell_of[g] = cell;
  }
  m.width = img.width;
  m.height = img.height;
  m.cells.assign(static_cast<std::size_t>(m.width) * m.height, kUnknown);
  // Grey, grey+alpha, RGB, RGBA: the mean of the colour channels; alpha apart (a pixel not
  // opaque is unknown in scale mode).
  const int n = img.channels, colours = (n == 2 || n == 4) ? n - 1 : n;
  bool any_free = false;
  for (int row = 0; row < img.height; ++row) {
    const unsigned char* p = img.px.data() + static_cast<std::size_t>(row) * img.width * n;
    // Row 0 of the image is the top; ours is the bottom.
    std::int8_t* out = m.cells.data() + static_cast<std::size_t>(img.height - 1 - row) * m.width;
    for (int x = 0; x < img.width; ++x, p += n) {
      int sum = 0;
      for (int c = 0; c < colours; ++c) sum += p[c];
      const int grey = colours == 1 ? sum : (sum + colours / 2) / colours;
      const std::int8_t cell =
          mode == Mode::Scale && colours != n && p[n - 1] < 255 ? kUnknown : cell_of[grey];
      any_free = any_free || cell == kFree;
      out[x] = cell;
    }
  }
  if (!any_free)
    throw SceneError(image_at, "occupancy map", "the map has no free cell (" + image_path + ")",
                     "check `negate` (0: white is free) and `free_thresh`, or give the map "
                     "the robot explored");
  return m;
}

std::vector<std::pair<std::string, std::string>> occupancy_map_files(const OccupancyMap& m,
                                                                     const std::string& yaml_path) {
  const std::size_t dot = yaml_path.find_last_of('.');
  const std::size_t slash = yaml_path.find_last_of('/');
  const std::string stem = (dot != std::string::npos && (slash == std::string::npos || dot > slash))
                               ? yaml_path.substr(0, dot)
                               : yaml_path;
  const std::string image_path = stem + ".pgm";
  const std::string image_name = image_path.substr(slash == std::string::npos ? 0 : slash + 1);

  std::string pgm = "P5\n" + std::to_string(m.width) + " " + std::to_string(m.height) + "\n255\n";
  pgm.reserve(pgm.size() + m.cells.size());
  for (int row = 0; row < m.height; ++row) {
    for (int x = 0; x < m.width; ++x) {
      const int v = m.at(x, m.height - 1 - row);
      unsigned char g = 205;
      if (v == kFree) {
        g = 254;
      } else if (v == kOccupied) {
        g = 0;
      } else if (v > 0 && v < kOccupied) {
        g = static_cast<unsigned char>(std::lround(255.0 * (1.0 - v / 100.0)));
      }
      pgm.push_back(static_cast<char>(g));
    }
  }
  std::ostringstream y;
  y << "image: " << image_name << "\n"
    << "mode: trinary\n"
    << "resolution: " << shortest(m.resolution) << "\n"
    << "origin: [" << shortest(m.origin_x) << ", " << shortest(m.origin_y) << ", "
    << shortest(m.origin_yaw) << "]\n"
    << "negate: 0\n"
    << "occupied_thresh: 0.65\n"
    << "free_thresh: 0.196\n";
  return {{image_path, std::move(pgm)}, {yaml_path, y.str()}};
}

void write_occupancy_map(const OccupancyMap& m, const std::string& yaml_path) {
  os::write_files_atomic(occupancy_map_files(m, yaml_path));
}

OccupancyMap rasterize_map(const map::GlobalMap& gm, double resolution, double padding) {
  if (!(resolution > 0))
    throw std::invalid_argument("rasterize_map: resolution must be positive, metres per cell");
  if (!(padding >= 0)) throw std::invalid_argument("rasterize_map: padding must be >= 0 metres");
  const map::Box& b = gm.bounds();
  OccupancyMap m;
  m.resolution = resolution;
  m.origin_x = b.min_corner().x() - padding;
  m.origin_y = b.min_corner().y() - padding;
  const double w = std::ceil((b.max_corner().x() - b.min_corner().x() + 2 * padding) / resolution),
               h = std::ceil((b.max_corner().y() - b.min_corner().y() + 2 * padding) / resolution);
  if (!(w * h <= static_cast<double>(kMaxCells)))  // before the casts: no overflow
    throw std::invalid_argument("rasterize_map: the grid would exceed " +
                                std::to_string(kMaxCells) + " cells; give a coarser resolution");
  m.width = static_cast<int>(w);
  m.height = static_cast<int>(h);
  m.cells.assign(static_cast<std::size_t>(m.width) * m.height, kOccupied);
  fill_rings(grid_rings(gm.free_space(), [&](const map::Point& p) { return m.to_grid(p); }),
             m.width, m.height,
             [&](int x, int y) { m.cells[static_cast<std::size_t>(y) * m.width + x] = kFree; });
  return m;
}

}  // namespace snav::building
