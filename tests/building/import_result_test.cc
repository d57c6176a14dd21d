#include "snav/building/import_result.h"

#include <gtest/gtest.h>

#include "snav/building/import_svg.h"

namespace snav::building {
namespace {

ImportResult two_rooms() {
  ImportResult r;
  r.kind = SourceKind::BimJson;
  r.source = "plan.json";
  sgraph::Room a;
  a.id = 1;
  a.contour = {{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};  // an L of 12 m^2
  a.center_given = false;
  sgraph::Room b;
  b.id = 2;
  b.name = "hall <north>";
  b.contour = {{4.2, 0}, {6, 0}, {6, 2}, {4.2, 2}};
  r.scene.rooms = {a, b};
  r.scene.doorways.push_back({7, 1, 2, {4.1, 1}, 0.8, sgraph::DoorState::Open, {}});
  DroppedRegion sliver;
  sliver.why = DroppedRegion::Why::Sliver;
  sliver.outline = map::rectangle(0, 4, 6, 4.05);
  sliver.area = 0.3;
  r.dropped.push_back(sliver);
  r.notes.push_back("door TAG 9 names rooms 3 and 4; the geometry says 1 and 2");
  return r;
}

TEST(ImportResult, SummaryListsRoomsDoorwaysAndWhatWasLeftOut) {
  const std::string s = import_summary(two_rooms());
  EXPECT_NE(s.find("2 rooms, 1 doorways"), std::string::npos) << s;
  EXPECT_NE(s.find("room 1  12.00 m^2, 6 corners"), std::string::npos) << s;
  EXPECT_NE(s.find("doorway 7  rooms 1 <-> 2, width 0.80 m"), std::string::npos) << s;
  EXPECT_NE(s.find("left out: a region of 0.30 m^2"), std::string::npos) << s;
  EXPECT_NE(s.find("sliver"), std::string::npos) << s;
  EXPECT_NE(s.find("note: door TAG 9"), std::string::npos) << s;
}

TEST(ImportResult, JsonCarriesTheSameFacts) {
  const nlohmann::json j = to_json(two_rooms());
  EXPECT_EQ(j.at("kind"), "bim-json");
  ASSERT_EQ(j.at("rooms").size(), 2u);
  EXPECT_NEAR(j.at("rooms")[0].at("area_m2").get<double>(), 12.0, 1e-9);
  EXPECT_EQ(j.at("doorways")[0].at("room2_id"), 2);
  EXPECT_EQ(j.at("dropped_regions")[0].at("why"), to_string(DroppedRegion::Why::Sliver));
}

TEST(ImportSvg, DrawsEveryRoomEscapedAndTheLeftOutRegion) {
  ImportSvg svg(map::Box(map::Point(-1, -1), map::Point(7, 5)));
  svg.add_source_polygons({map::rectangle(4, 0, 4.2, 2)}, "#888");
  svg.add_result(two_rooms());
  const std::string s = svg.str();
  EXPECT_NE(s.find("hall &lt;north&gt;"), std::string::npos);
  EXPECT_NE(s.find(">room 1<"), std::string::npos);
  EXPECT_EQ(s.find("<north>"), std::string::npos);
  EXPECT_NE(s.find("#e33"), std::string::npos);  // the sliver
  EXPECT_NE(s.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace snav::building
