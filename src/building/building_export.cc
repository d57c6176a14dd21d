#include "snav/building/building_export.h"

#include <stb_image_write.h>

#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "snav/building/segmentation_score.h"

namespace snav::building {

void OccupancyExport::validate() const {
  if (!(std::isfinite(resolution) && resolution >= 0.005 && resolution <= 1.0))
    throw std::invalid_argument("occupancy export resolution must be in [0.005, 1] m");
  if (!(std::isfinite(padding) && padding >= 0 && padding <= 10))
    throw std::invalid_argument("occupancy export padding must be in [0, 10] m");
}

OccupancyMap occupancy_of(const map::GlobalMap& map, const OccupancyExport& settings) {
  settings.validate();
  return rasterize_map(map, settings.resolution, settings.padding);
}

std::string label_png(const map::GlobalMap& map, const OccupancyMap& grid) {
  const LabelGrid labels = rasterize_rooms(map, grid);
  // rasterize_rooms labels a cell with its room's id; the image numbers rooms 1..n.
  if (map.rooms().size() >= 65536)
    throw std::invalid_argument("a label image holds at most 65535 rooms");
  std::unordered_map<int, int> number;
  for (const map::RoomContour& r : map.rooms())
    number.emplace(static_cast<int>(r.id), static_cast<int>(number.size()) + 1);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(grid.width) * grid.height * 3, 0);
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      const int id = labels.at(x, y);
      if (id == 0) continue;
      const auto it = number.find(id);
      const int k = it == number.end() ? 0 : it->second;
      unsigned char* px = &rgb[(static_cast<std::size_t>(grid.height - 1 - y) * grid.width + x) * 3];
      // (0, k / 256, k % 256): never a grey (those are no room) for 0 < k < 65536.
      px[0] = 0;
      px[1] = static_cast<unsigned char>((k >> 8) & 255);
      px[2] = static_cast<unsigned char>(k & 255);
    }
  std::string png;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size);
      },
      &png, grid.width, grid.height, 3, rgb.data(), grid.width * 3);
  return png;
}

}  // namespace snav::building
