// The segmentation yardstick on small grids whose scores are worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "snav/building/segmentation_score.h"
#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

// A grid from rows written top-down, as a picture: one digit per cell.
LabelGrid grid(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  LabelGrid g(w, h);
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x) g.at(x, h - 1 - row) = rows[row][x] - '0';
  return g;
}

void expect_score(const SegmentationScore& s, double precision, double recall, double mcc) {
  EXPECT_DOUBLE_EQ(s.precision, precision);
  EXPECT_DOUBLE_EQ(s.recall, recall);
  EXPECT_DOUBLE_EQ(s.mcc, mcc);
}

TEST(SegmentationScore, PerfectMatchScoresOne) {
  const LabelGrid truth = grid({"1110222", "1110222", "0000000"});
  LabelGrid ours = truth;
  for (int& c : ours.cells)
    if (c > 0) c += 4;  // other label numbers, same rooms
  const SegmentationScore s = score_segmentation(ours, truth);
  expect_score(s, 1, 1, 1);
  EXPECT_EQ(s.truth_rooms, 2);
  EXPECT_EQ(s.segmented_rooms, 2);
}

TEST(SegmentationScore, ATruthRoomSplitInHalvesHasFullPrecisionAndHalfRecall) {
  const LabelGrid truth = grid({"1111", "1111"});
  const LabelGrid ours = grid({"2233", "2233"});
  // Both halves map to the one truth room: the MCC does not see an over-segmentation.
  expect_score(score_segmentation(ours, truth), 1, 0.5, 1);
}

TEST(SegmentationScore, TwoClassesGiveTheBinaryMcc) {
  // Truth: room 1 on the left three columns, room 2 on the right three.
  const LabelGrid truth = grid({"111222", "111222"});
  // Ours: 7 takes two columns of room 1 and one cell of room 2; 9 the rest.
  const LabelGrid ours = grid({"779999", "779799"});
  const SegmentationScore s = score_segmentation(ours, truth);
  // 7 -> 1 (4 cells against 1), 9 -> 2 (5 against 2). Room 1 the positive class:
  const double tp = 4, fp = 1, fn = 2, tn = 5;
  const double binary =
      (tp * tn - fp * fn) / std::sqrt((tp + fp) * (tp + fn) * (tn + fp) * (tn + fn));
  EXPECT_NEAR(s.mcc, binary, 1e-12);
  EXPECT_NEAR(s.mcc, 18.0 / std::sqrt(1260.0), 1e-12);
  EXPECT_NEAR(s.precision, (4.0 / 5 + 5.0 / 7) / 2, 1e-12);
  EXPECT_NEAR(s.recall, (4.0 / 6 + 5.0 / 6) / 2, 1e-12);
}

TEST(SegmentationScore, AnInventedRoomCostsPrecisionAndMcc) {
  const LabelGrid truth = grid({"111100"});
  const LabelGrid ours = grid({"111103"});
  const SegmentationScore s = score_segmentation(ours, truth);
  // Cells: four right (class 1), one wrong (truth no room, ours a class of its own).
  // s = 5, c = 4, sum p t = 16, sum p^2 = sum t^2 = 17: (20 - 16) / sqrt(8 * 8).
  expect_score(s, 0.5, 1, 0.5);
  EXPECT_EQ(s.segmented_rooms, 2);
}

TEST(SegmentationScore, AMissedRoomCostsRecall) {
  const LabelGrid truth = grid({"1102"});
  const LabelGrid ours = grid({"1100"});
  const SegmentationScore s = score_segmentation(ours, truth);
  EXPECT_DOUBLE_EQ(s.precision, 1);
  EXPECT_DOUBLE_EQ(s.recall, 0.5);
  EXPECT_LT(s.mcc, 1);
}

TEST(SegmentationScore, RefusesGridsOfDifferentSizes) {
  EXPECT_THROW(score_segmentation(grid({"11"}), grid({"111"})), std::invalid_argument);
}

class LabelImage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("snav_label_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    geometry_.width = 5;
    geometry_.height = 3;
    geometry_.resolution = 1.0;  // metre cells: a pixel is a room's worth of area
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::filesystem::path dir_;
  OccupancyMap geometry_;
};

TEST_F(LabelImage, OneValueGivesItsConnectedParts) {
  // White rooms parted by a black line, as Bormann et al.'s ground truth draws them.
  const unsigned char px[] = {255, 255, 0, 255, 255,  //
                              255, 255, 0, 255, 255,  //
                              0,   0,   0, 0,   255};
  const std::string path = write("truth.pgm", "P5\n5 3\n255\n" + std::string(px, px + sizeof px));
  const LabelGrid g = load_label_image(path, geometry_);
  EXPECT_EQ(g.at(0, 2), 1);  // top-left: first in reading order
  EXPECT_EQ(g.at(4, 2), 2);
  EXPECT_EQ(g.at(4, 0), 2);
  EXPECT_EQ(g.at(0, 0), 0);
}

TEST_F(LabelImage, GreysAroundWhiteRoomsAreNoRoom) {
  // Bormann et al.'s ground truth as published: white rooms, black and anti-aliased grey
  // lines, the outside (and areas that are no room) grey.
  const unsigned char px[] = {255, 255, 108, 255, 180,  //
                              255, 255, 0,   255, 180,  //
                              170, 170, 170, 180, 180};
  const std::string path = write("truth.pgm", "P5\n5 3\n255\n" + std::string(px, px + sizeof px));
  const LabelGrid g = load_label_image(path, geometry_);
  EXPECT_EQ(g.at(0, 2), 1);
  EXPECT_EQ(g.at(1, 1), 1);
  EXPECT_EQ(g.at(3, 2), 2);
  for (int x : {0, 1, 2, 3, 4}) EXPECT_EQ(g.at(x, 0), 0) << x;  // the greys
  EXPECT_EQ(g.at(4, 2), 0);
  // At 10 cm cells, the one-pixel room on the right is a speck of the drawing (0.01 m^2).
  geometry_.resolution = 0.1;
  const LabelGrid fine = load_label_image(path, geometry_);
  EXPECT_EQ(fine.at(3, 2), 0);
  EXPECT_EQ(fine.at(0, 2), 0);  // four pixels, 0.04 m^2: a speck too
}

TEST_F(LabelImage, EachColourIsARoom) {
  std::string px;
  for (int k = 0; k < 15; ++k) {
    const int x = k % 5;
    px += x < 2    ? std::string("\xff\x00\x00", 3)
          : x == 2 ? std::string(3, '\0')
                   : std::string("\x00\x00\xff", 3);
  }
  const std::string path = write("truth.ppm", "P6\n5 3\n255\n" + px);
  const LabelGrid g = load_label_image(path, geometry_);
  EXPECT_EQ(g.at(0, 0), 1);
  EXPECT_EQ(g.at(2, 1), 0);
  EXPECT_EQ(g.at(4, 1), 2);
}

TEST_F(LabelImage, RefusesAnImageOfAnotherSizeOrNone) {
  const std::string path = write("small.pgm", "P5\n2 1\n255\n" + std::string(2, '\xff'));
  try {
    load_label_image(path, geometry_);
    FAIL() << "a 2x1 label image for a 5x3 map was accepted";
  } catch (const sgraph::SceneError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_NE(e.reason().find("2x1"), std::string::npos) << e.what();
    EXPECT_FALSE(e.fix().empty());
  }
  EXPECT_THROW(load_label_image((dir_ / "none.png").string(), geometry_), sgraph::SceneError);
  EXPECT_THROW(load_label_image(write("junk.png", "not an image"), geometry_), sgraph::SceneError);
}

// A truth cut short would score zero-filled pixels; it is refused.
TEST_F(LabelImage, RefusesATruncatedImage) {
  const std::string path = write("cut.pgm", "P5\n5 3\n255\n" + std::string(9, '\xff'));
  try {
    load_label_image(path, geometry_);
    FAIL() << "a label image of 9 of its 15 pixels was accepted";
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(e.reason().find("is truncated"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace snav::building
