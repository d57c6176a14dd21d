#include "snav/building/segmentation_score.h"

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "building/grid_components.h"
#include "building/image_file.h"
#include "building/polygon_raster.h"
#include "snav/os/input_file.h"
#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

// A label image may be this many times the input limit, as a map's image (dense bytes).
constexpr std::size_t kImageLimitFactor = 16;

// Per label of one grid, the label of the other grid it overlaps most (lowest on a tie) and
// by how many cells.
using Overlaps = std::map<std::pair<int, int>, std::size_t>;
std::map<int, std::pair<int, std::size_t>> best_matches(const Overlaps& overlap, bool by_first) {
  std::map<int, std::pair<int, std::size_t>> best;
  for (const auto& [pair, n] : overlap) {
    const int self = by_first ? pair.first : pair.second;
    const int other = by_first ? pair.second : pair.first;
    auto it = best.find(self);
    if (it == best.end() || n > it->second.second) best[self] = {other, n};
  }
  return best;
}

double mean_cover(const std::map<int, std::size_t>& area,
                  const std::map<int, std::pair<int, std::size_t>>& best) {
  if (area.empty()) return 0;
  double sum = 0;
  for (const auto& [label, n] : area) {
    const auto it = best.find(label);
    if (it != best.end()) sum += static_cast<double>(it->second.second) / n;
  }
  return sum / area.size();
}

}  // namespace

SegmentationScore score_segmentation(const LabelGrid& ours, const LabelGrid& truth) {
  if (ours.width != truth.width || ours.height != truth.height)
    throw std::invalid_argument("score_segmentation: the segmentation is " +
                                std::to_string(ours.width) + "x" + std::to_string(ours.height) +
                                " cells, the truth " + std::to_string(truth.width) + "x" +
                                std::to_string(truth.height));
  std::map<int, std::size_t> area_ours, area_truth;
  Overlaps overlap;
  for (std::size_t k = 0; k < ours.cells.size(); ++k) {
    const int a = ours.cells[k], b = truth.cells[k];
    if (a > 0) ++area_ours[a];
    if (b > 0) ++area_truth[b];
    if (a > 0 && b > 0) ++overlap[{a, b}];
  }
  SegmentationScore s;
  s.segmented_rooms = static_cast<int>(area_ours.size());
  s.truth_rooms = static_cast<int>(area_truth.size());
  if (area_ours.empty() && area_truth.empty()) {
    s.recall = s.precision = s.mcc = 1;
    return s;
  }
  const auto truth_of = best_matches(overlap, true);
  s.recall = mean_cover(area_truth, best_matches(overlap, false));
  s.precision = mean_cover(area_ours, truth_of);

  // Classes: truth labels, 0 for no room, and -a for a segmented room a matching none.
  std::map<int, double> t_k, p_k;
  double cells = 0, right = 0;
  for (std::size_t k = 0; k < ours.cells.size(); ++k) {
    const int a = ours.cells[k], b = truth.cells[k];
    if (a <= 0 && b <= 0) continue;
    int predicted = 0;
    if (a > 0) {
      const auto it = truth_of.find(a);
      predicted = it == truth_of.end() ? -a : it->second.first;
    }
    cells += 1;
    right += predicted == b ? 1 : 0;
    t_k[b] += 1;
    p_k[predicted] += 1;
  }
  double pt = 0, pp = 0, tt = 0;
  for (const auto& [c, n] : t_k) {
    tt += n * n;
    const auto it = p_k.find(c);
    if (it != p_k.end()) pt += n * it->second;
  }
  for (const auto& [c, n] : p_k) pp += n * n;
  const double denominator = (cells * cells - pp) * (cells * cells - tt);
  if (denominator <= 0) {
    s.mcc = right == cells ? 1 : 0;
  } else {
    s.mcc = (right * cells - pt) / std::sqrt(denominator);
  }
  return s;
}

LabelGrid load_label_image(const std::string& path, const OccupancyMap& geometry) {
  // m^2: a part of a grey truth smaller than this is a speck of the drawing, not a room.
  constexpr double kMinTruthRoomArea = 0.25;
  std::string bytes;
  try {
    bytes = os::read_input_file(path, "label image", kImageLimitFactor * os::input_limit());
  } catch (const os::InputFileError& e) {
    throw sgraph::SceneError({path, 0}, "label image", e.reason(),
                             "give the ground truth's label image");
  }
  // The size from the header before decoding: a label image must match its map.
  int w = 0, h = 0;
  std::string why;
  if (!image_size(bytes, w, h, why))
    throw sgraph::SceneError({path, 0}, "label image", "it " + why,
                             "give a PGM (P5), PNG or BMP image");
  if (w != geometry.width || h != geometry.height)
    throw sgraph::SceneError({path, 0}, "label image",
                             "it is " + std::to_string(w) + "x" + std::to_string(h) +
                                 " pixels, the map " + std::to_string(geometry.width) + "x" +
                                 std::to_string(geometry.height),
                             "give the label image of this map, pixel for pixel");
  Image img;
  if (!decode_image(bytes, static_cast<long long>(w) * h, img, why))
    throw sgraph::SceneError({path, 0}, "label image", "it " + why,
                             "give a PGM (P5), PNG or BMP image");
  std::string().swap(bytes);
  const int n = img.channels;
  const unsigned char* const px = img.px.data();
  // Image rows top-down, alpha left out. A colour image: each colour but the greys is a
  // room. A grey one: the 4-connected parts of its brightest value (Bormann et al.'s white
  // rooms parted by black lines, with the outside and anti-aliased lines in greys between).
  const std::size_t cells = static_cast<std::size_t>(w) * h;
  auto grey = [&](std::size_t k) {
    const unsigned char* p = px + k * n;
    return n < 3 || (p[0] == p[1] && p[1] == p[2]);
  };
  bool colour = false;
  for (std::size_t k = 0; k < cells && !colour; ++k) colour = !grey(k);
  std::vector<int> image_labels(cells, 0);
  if (colour) {
    std::map<long, int> label_of_key;
    for (std::size_t k = 0; k < cells; ++k) {
      if (grey(k)) continue;
      const unsigned char* p = px + k * n;
      const long key = (long{p[0]} << 16) | (long{p[1]} << 8) | p[2];
      image_labels[k] =
          label_of_key.emplace(key, static_cast<int>(label_of_key.size()) + 1).first->second;
    }
  } else {
    // White is 250 and up (the published truths use 254 and 255); an image with no white
    // (a mask of 0 and 1) has its brightest value for rooms.
    unsigned char brightest = 0;
    for (std::size_t k = 0; k < cells; ++k) brightest = std::max(brightest, px[k * n]);
    const unsigned char white = std::min<unsigned char>(brightest, 250);
    std::vector<char> mask(cells, 0);
    for (std::size_t k = 0; k < cells; ++k) mask[k] = brightest > 0 && px[k * n] >= white;
    const Components parts = connected_components(mask, w, h, false);
    // Specks (stray pixels of the drawing) are no room: parts under kMinTruthRoomArea.
    std::vector<std::size_t> size(cells, 0);
    for (std::size_t k = 0; k < cells; ++k)
      if (mask[k]) ++size[parts.id[k]];
    const double cell_area = geometry.resolution * geometry.resolution;
    std::vector<int> number(cells, 0);
    int rooms = 0;
    for (std::size_t k = 0; k < cells; ++k) {
      if (!mask[k] || size[parts.id[k]] * cell_area < kMinTruthRoomArea) continue;
      int& label = number[parts.id[k]];
      if (label == 0) label = ++rooms;  // reading order: the first pixel of each part
      image_labels[k] = label;
    }
  }
  LabelGrid out(w, h);
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x)
      out.at(x, h - 1 - row) = image_labels[static_cast<std::size_t>(row) * w + x];
  return out;
}

LabelGrid rasterize_rooms(const map::GlobalMap& gm, const OccupancyMap& geometry) {
  LabelGrid out(geometry.width, geometry.height);
  for (const map::RoomContour& room : gm.rooms()) {
    const int id = static_cast<int>(room.id);
    fill_rings(grid_rings(map::MultiPolygon{room.polygon},
                          [&](const map::Point& p) { return geometry.to_grid(p); }),
               out.width, out.height, [&](int x, int y) { out.at(x, y) = id; });
  }
  return out;
}

}  // namespace snav::building
