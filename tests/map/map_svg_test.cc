#include "snav/map/map_svg.h"

#include <gtest/gtest.h>

#include "snav/sgraph/scene_loader.h"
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

TEST(XmlEscape, SpecialCharactersControlCharactersAndBadBytes) {
  EXPECT_EQ(xml_escape("<a href=\"x\">Tom's & Jerry's</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom&apos;s &amp; Jerry&apos;s&lt;/a&gt;");
  // Not allowed in XML 1.0, or terminal escapes: U+FFFD in their place.
  EXPECT_EQ(xml_escape(std::string("a\x1b[31mb\x00"
                                   "c",
                                   9)),
            "a\xef\xbf\xbd[31mb\xef\xbf\xbd"
            "c");
  EXPECT_EQ(xml_escape("\x7f\xc2\x9b"), "\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(xml_escape("caf\xe9 \xef\xbf\xbf"), "caf\xef\xbf\xbd \xef\xbf\xbd");
  EXPECT_EQ(xml_escape("\xed\xa0\x80"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");  // a surrogate
  // Allowed, and kept in an attribute value too.
  EXPECT_EQ(xml_escape("a\tb\nc\rd"), "a&#9;b&#10;c&#13;d");
  EXPECT_EQ(xml_escape("caf\xc3\xa9 \xf0\x9f\x9a\xaa"), "caf\xc3\xa9 \xf0\x9f\x9a\xaa");
}

TEST(MapSvg, RoomNamesAndLabelsAreEscaped) {
  sgraph::Scene scene = sgraph::parse_scene(test::two_room_scene(), "t.yaml").scene;
  scene.rooms[0].name = "<script>alert('x')</script> & \"q\"";
  scene.rooms[1].name = std::string("bell\x07", 5);  // as a scene built in code could hold
  const GlobalMap m = GlobalMap::build(scene);
  MapSvg svg(m);
  svg.add_marker(Point(1, 1), "#f00", "start <1>");
  const std::string a = svg.str();
  EXPECT_EQ(a.find("<script>"), std::string::npos);
  EXPECT_NE(a.find(">&lt;script&gt;alert(&apos;x&apos;)&lt;/script&gt; &amp; &quot;q&quot;<"),
            std::string::npos);
  EXPECT_NE(a.find(">bell\xef\xbf\xbd<"), std::string::npos);
  EXPECT_NE(a.find(">start &lt;1&gt;<"), std::string::npos);
  EXPECT_EQ(a.find('\x07'), std::string::npos);
}

}  // namespace
}  // namespace snav::map
