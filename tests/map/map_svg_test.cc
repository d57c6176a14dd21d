#include "map/map_svg.h"

#include <gtest/gtest.h>

#include "sgraph/scene_loader.h"
#include "test_support.h"

namespace snav::map {
namespace {

TEST(MapSvg, DrawsNamesIdsDoorwaysAndOptionalSdf) {
  const GlobalMap m = GlobalMap::build(sgraph::parse_scene(test::two_room_scene(), "t.yaml").scene);
  MapSvg plain(m);
  const std::string a = plain.str();
  EXPECT_EQ(a.rfind("<svg", 0), 0u);
  EXPECT_NE(a.find(">kitchen<"), std::string::npos);
  EXPECT_NE(a.find(">lobby<"), std::string::npos);
  EXPECT_NE(a.find(">id 2<"), std::string::npos);
  EXPECT_NE(a.find(">d100<"), std::string::npos);
  EXPECT_EQ(a.find("data:image/png;base64,"), std::string::npos);
  MapSvg heat(m);
  heat.add_sdf();
  heat.add_map();
  const std::string b = heat.str();
  EXPECT_NE(b.find("data:image/png;base64,iVBORw0KGgo"), std::string::npos);  // a PNG signature
  EXPECT_LT(b.find("<image"), b.find(">kitchen<"));  // heat map under the contours
}

}  // namespace
}  // namespace snav::map
