// The yardstick of a room segmentation against a ground truth, on the map's cells.
//
// Bormann et al. (ICRA 2016): recall is, for each truth room, the share of its area covered
// by its best-matching segmented room (the one overlapping it most), averaged over the truth
// rooms; precision is, for each segmented room, the share of its area covered by its
// best-matching truth room, averaged over the segmented rooms. A truth room split in two
// halves gives precision 1 and recall 0.5.
//
// MAORIS (Mielle et al. 2018) use the Matthews correlation coefficient of the pixels. Here:
// each segmented room is mapped to the truth room it overlaps most (a segmented room that
// overlaps no truth room becomes a class of its own, so its cells all count as errors);
// the cells that are a room in either grid are then classified, truth against mapped
// segmentation, with "no room" (label 0) a class of its own; and the multiclass MCC of
// Gorodkin (2004), R_K, is computed from their confusion matrix C:
//   R_K = (c s - sum_k p_k t_k) / sqrt((s^2 - sum_k p_k^2) (s^2 - sum_k t_k^2))
// with s the number of cells, c the cells classed right, t_k the cells of truth class k and
// p_k the cells predicted as k. With two classes it is the binary MCC. When a factor under the
// root is zero (a single class on one side) R_K is 1 if every cell is right, else 0. Since
// every segmented room maps to one truth room, an over-segmentation (a truth room in two
// halves) keeps R_K at 1: recall is what shows it.
#pragma once

#include <string>

#include "snav/building/occupancy_map.h"
#include "snav/map/global_map.h"

namespace snav::building {

struct SegmentationScore {
  double recall = 0, precision = 0, mcc = 0;
  int truth_rooms = 0, segmented_rooms = 0;
};

/// Scores `ours` against `truth` (same size, else std::invalid_argument). Empty grids (no
/// room on either side) score 1, 1, 1; no room on one side only, 0.
SegmentationScore score_segmentation(const LabelGrid& ours, const LabelGrid& truth);

/// A ground-truth label image (PGM, PNG, BMP...; image row 0 is the top) on the cells of
/// `geometry`. A grey image (every pixel R = G = B): the rooms are the 4-connected parts of
/// its white (250 and up; the brightest value where none is that white), as in Bormann et
/// al.'s ground truth (white rooms parted by black lines, the outside grey); parts under
/// 0.25 m^2 are specks of the drawing, and every other pixel is no room. A colour image: each colour that is not a
/// grey is one room. Labels 1..n in reading order. Throws sgraph::SceneError naming the file
/// for an image that is missing, does not decode, or differs from the map in size.
LabelGrid load_label_image(const std::string& path, const OccupancyMap& geometry);

/// The rooms of `map` on the cells of `geometry` (a cell takes the id of the room holding its
/// centre; 0 outside every room): a scene's ground truth for score_segmentation.
LabelGrid rasterize_rooms(const map::GlobalMap& map, const OccupancyMap& geometry);

}  // namespace snav::building
