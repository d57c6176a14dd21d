// Occupancy maps in and out: map_server's keys and modes, the refusals, a write/load round
// trip and the free space of a scene rasterised.
#include "snav/building/occupancy_map.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "snav/map/map_svg.h"
#include "snav/sgraph/grid_building.h"
#include "snav/sgraph/scene_error.h"

namespace snav::building {
namespace {

// The bytes of a data URI's base64 payload (map::png_data_uri makes PNGs for the tests).
std::string from_data_uri(const std::string& uri) {
  const std::string b64 = uri.substr(uri.find(',') + 1);
  std::string out;
  int bits = 0;
  unsigned value = 0;  // the last few bits only: an int would overflow on a long payload
  for (char ch : b64) {
    const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(table, ch);
    if (ch == '=' || at == nullptr) break;
    value = ((value << 6) | static_cast<unsigned>(at - table)) & 0xFFFFFFu;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((value >> bits) & 0xff));
    }
  }
  return out;
}

class OccupancyMapFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("snav_occ_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string yaml(const std::string& image, const std::string& extra = "negate: 0\n",
                   const std::string& thresholds = "occupied_thresh: 0.65\nfree_thresh: 0.196\n") {
    return write("map.yaml", "image: " + image + "\nresolution: 0.1\norigin: [1.5, -2.0, 0.0]\n" +
                                 extra + thresholds);
  }
  // Expects a refusal naming the YAML, the words `about` and a fix.
  void expect_refused(const std::string& yaml_path, const std::string& about) {
    try {
      load_occupancy_map(yaml_path);
      ADD_FAILURE() << "accepted; expected a refusal about " << about;
    } catch (const sgraph::SceneError& e) {
      EXPECT_EQ(e.where().file, yaml_path) << e.what();
      EXPECT_NE(std::string(e.what()).find(about), std::string::npos) << e.what();
      EXPECT_FALSE(e.fix().empty()) << e.what();
    }
  }
  std::filesystem::path dir_;
};

// 3 x 2, top row: free, occupied, unknown; bottom row: free, free, occupied.
const std::string kP2 = "P2\n# a comment\n3 2\n255\n254 0 205\n254 254 0\n";

TEST_F(OccupancyMapFiles, LoadsAsciiPgmWithRowZeroAtTheTop) {
  write("m.pgm", kP2);
  const OccupancyMap m = load_occupancy_map(yaml("m.pgm"));
  ASSERT_EQ(m.width, 3);
  ASSERT_EQ(m.height, 2);
  EXPECT_EQ(m.at(0, 1), kFree);
  EXPECT_EQ(m.at(1, 1), kOccupied);
  EXPECT_EQ(m.at(2, 1), kUnknown);
  EXPECT_EQ(m.at(2, 0), kOccupied);
  EXPECT_DOUBLE_EQ(m.resolution, 0.1);
  EXPECT_DOUBLE_EQ(m.origin_x, 1.5);
  EXPECT_DOUBLE_EQ(m.origin_y, -2.0);
}

TEST_F(OccupancyMapFiles, NegateScaleAndRawModes) {
  write("m.pgm", "P2\n4 1\n255\n0 255 128 30\n");
  const OccupancyMap neg = load_occupancy_map(yaml("m.pgm", "negate: 1\n"));
  EXPECT_EQ(neg.at(0, 0), kFree);
  EXPECT_EQ(neg.at(1, 0), kOccupied);
  const OccupancyMap scale = load_occupancy_map(yaml("m.pgm", "negate: 0\nmode: scale\n"));
  // 128: p = 0.498, between the thresholds: 99 (0.498 - 0.196) / (0.65 - 0.196) = 66.
  EXPECT_EQ(scale.at(2, 0), 66);
  EXPECT_EQ(scale.at(3, 0), kOccupied);
  const OccupancyMap raw = load_occupancy_map(yaml("m.pgm", "negate: 0\nmode: raw\n"));
  EXPECT_EQ(raw.at(0, 0), 0);
  EXPECT_EQ(raw.at(1, 0), kUnknown);  // 255 > 100
  EXPECT_EQ(raw.at(3, 0), 30);
}

TEST_F(OccupancyMapFiles, ColourMeansAndAlphaInScaleMode) {
  // RGBA: a white opaque pixel, a white half-transparent one, a red one (mean 85: occupied).
  const unsigned char px[] = {255, 255, 255, 255, 255, 255, 255, 100, 255, 0, 0, 255};
  write("m.png", from_data_uri(map::png_data_uri(px, 3, 1, 4)));
  const OccupancyMap tri = load_occupancy_map(yaml("m.png"));
  EXPECT_EQ(tri.at(0, 0), kFree);
  EXPECT_EQ(tri.at(1, 0), kFree);  // alpha counts only in scale mode
  EXPECT_EQ(tri.at(2, 0), kOccupied);
  const OccupancyMap scale = load_occupancy_map(yaml("m.png", "negate: 0\nmode: scale\n"));
  EXPECT_EQ(scale.at(1, 0), kUnknown);
}

TEST_F(OccupancyMapFiles, WriteThenLoadGivesTheSameCells) {
  OccupancyMap m;
  m.width = 7;
  m.height = 4;
  m.resolution = 0.05;
  m.origin_x = -3.25;
  m.origin_y = 0.1;
  m.origin_yaw = 0.3;
  for (int k = 0; k < m.width * m.height; ++k)
    m.cells.push_back(k % 3 == 0 ? kFree : k % 3 == 1 ? kOccupied : kUnknown);
  const std::string path = (dir_ / "out.yaml").string();
  write_occupancy_map(m, path);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out.pgm"));
  const OccupancyMap back = load_occupancy_map(path);
  EXPECT_EQ(back.width, m.width);
  EXPECT_EQ(back.height, m.height);
  EXPECT_EQ(back.cells, m.cells);
  EXPECT_DOUBLE_EQ(back.resolution, m.resolution);
  EXPECT_DOUBLE_EQ(back.origin_x, m.origin_x);
  EXPECT_DOUBLE_EQ(back.origin_yaw, m.origin_yaw);
}

TEST_F(OccupancyMapFiles, Refusals) {
  write("m.pgm", kP2);
  expect_refused(yaml("missing.pgm"), "missing.pgm");
  write("junk.png", "this is no image at all");
  expect_refused(yaml("junk.png"), "does not decode");
  write("bad.pgm", "P2\n3 2\n255\n1 2\n");
  expect_refused(yaml("bad.pgm"), "fewer than");
  expect_refused(write("list.yaml", "- 1\n- 2\n"), "map_server map YAML");
  expect_refused(write("scene.yaml", "rooms: []\ndoorways: []\n"), "rooms");
  expect_refused(yaml("m.pgm", "negate: 0\nresolutoin: 2\n"), "resolutoin");
  expect_refused(yaml("m.pgm", ""), "negate");
  expect_refused(yaml("m.pgm", "negate: 2\n"), "negate");
  expect_refused(yaml("m.pgm", "negate: 0\nmode: fancy\n"), "fancy");
  expect_refused(yaml("m.pgm", "negate: 0\n", "occupied_thresh: 0.2\nfree_thresh: 0.5\n"),
                 "free_thresh");
  expect_refused(yaml("m.pgm", "negate: 0\n", "occupied_thresh: 1.5\nfree_thresh: 0.1\n"),
                 "[0, 1]");
  expect_refused(write("r.yaml",
                       "image: m.pgm\nresolution: 0\norigin: [0, 0, 0]\nnegate: 0\n"
                       "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                 "not positive");
  expect_refused(write("o.yaml",
                       "image: m.pgm\nresolution: 0.05\norigin: [0, 0]\nnegate: 0\n"
                       "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                 "origin");
  write("full.pgm", "P2\n2 2\n255\n0 0\n205 0\n");
  expect_refused(yaml("full.pgm"), "no free cell");
}

// A binary PGM of 4 x 1 grey values 0..maxval (one byte each).
std::string p5(int maxval, const std::string& values) {
  return "P5\n" + std::to_string(values.size()) + " 1\n" + std::to_string(maxval) + "\n" + values;
}

TEST_F(OccupancyMapFiles, BinaryPgmIsScaledByItsMaximumAsAsciiIs) {
  // maxval 100: 100 is white (free), 0 black (occupied), 80 of 100 is 204 (unknown).
  write("b.pgm", p5(100, std::string{100, 0, 80, 100}));
  write("a.pgm", "P2\n4 1\n100\n100 0 80 100\n");
  const OccupancyMap b = load_occupancy_map(yaml("b.pgm"));
  const OccupancyMap a = load_occupancy_map(yaml("a.pgm"));
  EXPECT_EQ(b.cells, a.cells);
  EXPECT_EQ(b.at(0, 0), kFree);
  EXPECT_EQ(b.at(1, 0), kOccupied);
  EXPECT_EQ(b.at(2, 0), kUnknown);
  // Two bytes a sample above 255, big-endian: 1000 of 1000 is white.
  write("w.pgm", std::string("P5\n2 1\n1000\n") + "\x03\xe8" + std::string(2, '\0'));
  const OccupancyMap w = load_occupancy_map(yaml("w.pgm"));
  EXPECT_EQ(w.at(0, 0), kFree);
  EXPECT_EQ(w.at(1, 0), kOccupied);
  write("over.pgm", p5(100, std::string{100, 0, 101, 100}));
  expect_refused(yaml("over.pgm"), "above its maximum value 100");
}

TEST_F(OccupancyMapFiles, ImagesCutShortAreRefusedNotZeroFilled) {
  // A header promising 20000 x 20000 pixels, and 100 bytes.
  write("cut.pgm", "P5\n20000 20000\n255\n" + std::string(100, '\xfe'));
  OccupancyMap m;
  EXPECT_THROW(m = load_occupancy_map(yaml("cut.pgm"), kMaxCells), sgraph::SceneError);
  expect_refused(yaml("cut.pgm"), "above the import's budget");  // the default budget first
  try {
    load_occupancy_map(yaml("cut.pgm"), kMaxCells);
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("is truncated"), std::string::npos) << e.what();
  }
  write("rows.pgm", "P5\n4 3\n255\n" + std::string(8, '\xfe'));  // two rows of three
  expect_refused(yaml("rows.pgm"), "only 8 bytes follow");
  // A PNG cut before its IEND chunk, and one cut inside its image data.
  const unsigned char px[] = {254, 254, 0, 254, 254, 0, 0, 0, 0};
  const std::string png = from_data_uri(map::png_data_uri(px, 3, 3, 1));
  write("ok.png", png);
  EXPECT_EQ(load_occupancy_map(yaml("ok.png")).at(0, 2), kFree);
  write("noend.png", png.substr(0, png.size() - 12));
  expect_refused(yaml("noend.png"), "before its IEND chunk");
  write("inside.png", png.substr(0, png.size() - 20));
  expect_refused(yaml("inside.png"), "truncated");
}

TEST_F(OccupancyMapFiles, TheBudgetOfCellsIsCheckedOnTheHeaderBeforeDecoding) {
  write("m.pgm", kP2);
  EXPECT_EQ(load_occupancy_map(yaml("m.pgm"), 6).width, 3);
  try {
    load_occupancy_map(yaml("m.pgm"), 5);
    ADD_FAILURE() << "a 6-cell map accepted with a budget of 5";
  } catch (const sgraph::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("3 x 2 = 6 cells, above the import's budget of 5 cells"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.fix().find("--max-cells 6"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_occupancy_map(yaml("m.pgm"), 0), std::invalid_argument);
}

TEST_F(OccupancyMapFiles, AMapBeyondTheCoordinatesASceneMayHoldIsRefused) {
  write("m.pgm", kP2);
  expect_refused(write("far.yaml",
                       "image: m.pgm\nresolution: 0.1\norigin: [9999.9, -9999, 0]\n"
                       "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                 "beyond the 10000 m a scene may reach");
  EXPECT_EQ(load_occupancy_map(write("near.yaml",
                                     "image: m.pgm\nresolution: 0.1\norigin: [9999.6, -9999, 0]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"))
                .width,
            3);
}

TEST(OccupancyMap, CellCentresTurnWithTheOriginYaw) {
  OccupancyMap m;
  m.resolution = 0.5;
  m.origin_x = 1;
  m.origin_y = 2;
  m.origin_yaw = M_PI / 2;
  const map::Point p = m.to_world(1.5, 0.5);  // cell (1, 0): 0.75 m along the grid's x
  EXPECT_NEAR(p.x(), 1 - 0.25, 1e-12);
  EXPECT_NEAR(p.y(), 2 + 0.75, 1e-12);
  const map::Point g = m.to_grid(p);
  EXPECT_NEAR(g.x(), 1.5, 1e-12);
  EXPECT_NEAR(g.y(), 0.5, 1e-12);
}

TEST(OccupancyMap, RasterisedFreeSpaceOpenDoorsFreeClosedOnesNot) {
  sgraph::GridBuildingSpec spec;
  spec.rows = 1;
  spec.cols = 3;
  spec.extra_doorways = 0;
  spec.centred_doors = true;
  sgraph::Scene scene = sgraph::make_grid_building(spec);
  ASSERT_EQ(scene.doorways.size(), 2u);
  scene.doorways[1].state = sgraph::DoorState::Closed;
  const map::GlobalMap gm = map::GlobalMap::build(scene);
  const OccupancyMap m = rasterize_map(gm, 0.05, 0.5);
  std::size_t free = 0;
  for (auto c : m.cells) free += c == kFree;
  EXPECT_NEAR(free * 0.05 * 0.05, gm.free_area(), 0.02 * gm.free_area());
  auto cell_at = [&](const sgraph::Vec2& p) {
    const map::Point g = m.to_grid(map::Point(p.x, p.y));
    return m.at(static_cast<int>(g.x()), static_cast<int>(g.y()));
  };
  EXPECT_EQ(cell_at(scene.doorways[0].pos), kFree);
  EXPECT_EQ(cell_at(scene.doorways[1].pos), kOccupied);
  EXPECT_EQ(m.at(0, 0), kOccupied);  // the padding
  EXPECT_THROW(rasterize_map(gm, 0, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace snav::building
