#include "snav/building/wall_pairing.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace snav::building {
namespace {

Element face(long long tag, double x, double y, double nx, double ny, double length) {
  Element e;
  e.tag = tag;
  e.corner = map::Point(x, y);
  e.normal = map::Point(nx, ny);
  e.length = length;
  return e;
}

double area_of(const PairedWalls& w) {
  std::vector<map::Polygon> boxes;
  for (const Element& e : w.walls) boxes.push_back(element_box(e));
  std::vector<const map::Polygon*> parts;
  for (const map::Polygon& b : boxes) parts.push_back(&b);
  return map::bg::area(map::union_of(parts));
}

TEST(WallPairing, TwoFacesOfOneWallMakeOneBoxSpanningThem) {
  // The north face (normal +y) at y = 0.2 running east, the south face at y = 0 running west.
  const PairedWalls w = pair_faces({face(1, 0, 0.2, 0, 1, 4), face(101, 4, 0, 0, -1, 4)});
  EXPECT_EQ(w.paired, 2);
  EXPECT_EQ(w.unpaired, 0);
  ASSERT_EQ(w.walls.size(), 1u);
  EXPECT_NEAR(w.walls[0].thickness, 0.2, 1e-12);
  EXPECT_NEAR(map::bg::area(element_box(w.walls[0])), 0.8, 1e-9);
}

TEST(WallPairing, ALoneFaceGetsTheDefaultThicknessBehindIt) {
  PairingSettings st;
  st.default_thickness = 0.12;
  const PairedWalls w = pair_faces({face(1, 0, 0, 0, 1, 3)}, st);
  EXPECT_EQ(w.unpaired, 1);
  ASSERT_EQ(w.walls.size(), 1u);
  const map::Box env = map::bg::return_envelope<map::Box>(element_box(w.walls[0]));
  EXPECT_NEAR(env.min_corner().y(), -0.12, 1e-12);
  EXPECT_NEAR(env.max_corner().y(), 0.0, 1e-12);
}

TEST(WallPairing, FacesAcrossARoomOrTooFarApartStayUnpaired) {
  // Normals facing each other: the space between them is a gap, not a wall.
  PairedWalls w = pair_faces({face(1, 0, 0, 0, 1, 4), face(2, 4, 0.3, 0, -1, 4)});
  EXPECT_EQ(w.paired, 0);
  // 0.8 m apart: more than max_gap.
  w = pair_faces({face(1, 0, 0.8, 0, 1, 4), face(2, 4, 0, 0, -1, 4)});
  EXPECT_EQ(w.paired, 0);
  // 10 degrees off parallel.
  const double a = 10 * M_PI / 180;
  w = pair_faces({face(1, 0, 0.2, 0, 1, 4), face(2, 4, 0, std::sin(a), -std::cos(a), 4)});
  EXPECT_EQ(w.paired, 0);
  // Parallel but side by side, not overlapping along the wall.
  w = pair_faces({face(1, 0, 0.2, 0, 1, 4), face(2, 9, 0, 0, -1, 4)});
  EXPECT_EQ(w.paired, 0);
}

TEST(WallPairing, OneLongFaceAgainstTwoShortOnesFillsTheWholeWall) {
  // North face 0..6 at y = 0.15; south faces 0..3 and 3..6 at y = 0 (a wall meets it).
  const PairedWalls w =
      pair_faces({face(1, 0, 0.15, 0, 1, 6), face(2, 3, 0, 0, -1, 3), face(3, 6, 0, 0, -1, 3)});
  EXPECT_EQ(w.paired, 3);
  EXPECT_NEAR(area_of(w), 6 * 0.15, 1e-6);
}

TEST(WallPairing, BoxesPassThroughAndDoorsAreLeftOut) {
  Element box = face(1, 0, 0, 0, 1, 2);
  box.thickness = 0.2;
  Element door = face(2, 0, 3, 0, 1, 1);
  door.type = Element::Type::Door;
  const PairedWalls w = pair_faces({box, door});
  ASSERT_EQ(w.walls.size(), 1u);
  EXPECT_EQ(w.walls[0].tag, 1);
  EXPECT_EQ(w.paired + w.unpaired, 0);
}

TEST(WallPairing, SettingsAreValidated) {
  PairingSettings st;
  st.max_gap = 0.01;
  try {
    st.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_gap"), std::string::npos);
  }
  st = {};
  st.default_thickness = 0;
  EXPECT_THROW(pair_faces({}, st), std::invalid_argument);
}

}  // namespace
}  // namespace snav::building
