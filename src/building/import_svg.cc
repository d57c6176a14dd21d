#include "snav/building/import_svg.h"

#include <cmath>
#include <cstdio>

#include "snav/map/map_svg.h"

namespace snav::building {
namespace {

std::string fmt(double v) { return map::svg_number(v); }

// Distinct, light fills for neighbouring rooms (golden-angle hues).
std::string room_fill(std::size_t k) {
  const double h = std::fmod(k * 137.508, 360.0);
  return "hsl(" + fmt(h) + ",70%,72%)";
}

std::vector<map::Point> points_of(const std::vector<sgraph::Vec2>& ring) {
  std::vector<map::Point> out;
  for (const sgraph::Vec2& v : ring) out.emplace_back(v.x, v.y);
  return out;
}

}  // namespace

ImportSvg::ImportSvg(const map::Box& view, double pixels_per_metre)
    : view_(view), scale_(pixels_per_metre) {}

double ImportSvg::sx(double x) const { return (x - view_.min_corner().x()) * scale_; }
double ImportSvg::sy(double y) const { return (view_.max_corner().y() - y) * scale_; }

std::string ImportSvg::ring_path(const std::vector<map::Point>& ring) const {
  std::string d;
  for (std::size_t k = 0; k < ring.size(); ++k)
    d += (k ? "L" : "M") + fmt(sx(ring[k].x())) + " " + fmt(sy(ring[k].y())) + " ";
  return d + "Z ";
}

void ImportSvg::add_source_polygons(const std::vector<map::Polygon>& polys,
                                    const std::string& fill) {
  for (const map::Polygon& p : polys) {
    std::string d = ring_path(p.outer());
    for (const auto& inner : p.inners()) d += ring_path({inner.begin(), inner.end()});
    body_ += "<path d=\"" + d + "\" fill=\"" + map::xml_escape(fill) +
             "\" fill-rule=\"evenodd\" stroke=\"none\"/>\n";
  }
}

void ImportSvg::add_source_image(const std::string& data_uri, const map::Point& origin,
                                 double width, double height, double yaw) {
  // SVG's y axis points down: place the image's top-left at the origin's row plus height,
  // then turn it about the origin (clockwise on screen for a positive yaw in the map).
  const double deg = -yaw * 180.0 / M_PI;
  body_ += "<image x=\"" + fmt(sx(origin.x())) + "\" y=\"" + fmt(sy(origin.y() + height)) +
           "\" width=\"" + fmt(width * scale_) + "\" height=\"" + fmt(height * scale_) +
           "\" transform=\"rotate(" + fmt(deg) + " " + fmt(sx(origin.x())) + " " +
           fmt(sy(origin.y())) +
           ")\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" href=\"" +
           data_uri + "\"/>\n";
}

void ImportSvg::add_result(const ImportResult& r,
                           const std::map<sgraph::Id, map::Point>& label_at) {
  for (std::size_t k = 0; k < r.scene.rooms.size(); ++k) {
    const sgraph::Room& room = r.scene.rooms[k];
    if (!room.has_contour()) continue;
    std::string d = ring_path(points_of(room.contour));
    for (const auto& h : room.holes) d += ring_path(points_of(h));
    body_ += "<path d=\"" + d + "\" fill=\"" + room_fill(k) +
             "\" fill-opacity=\"0.6\" fill-rule=\"evenodd\" stroke=\"#223\" "
             "stroke-width=\"1.5\"/>\n";
    const auto given = label_at.find(room.id);
    map::Point c;
    if (room.center_given) {
      c = map::Point(room.center.x, room.center.y);
    } else if (given != label_at.end()) {
      c = given->second;
    } else {
      map::Polygon poly;
      for (const map::Point& p : points_of(room.contour)) poly.outer().push_back(p);
      map::bg::correct(poly);
      c = map::interior_point(poly);
    }
    body_ += "<text x=\"" + fmt(sx(c.x())) + "\" y=\"" + fmt(sy(c.y())) +
             "\" font-size=\"12\" text-anchor=\"middle\" font-family=\"sans-serif\">" +
             map::xml_escape(room.name.empty() ? "room " + std::to_string(room.id) : room.name) +
             "</text>\n";
  }
  for (const sgraph::Doorway& dw : r.scene.doorways) {
    body_ += "<circle cx=\"" + fmt(sx(dw.pos.x)) + "\" cy=\"" + fmt(sy(dw.pos.y)) + "\" r=\"" +
             fmt(0.5 * dw.width * scale_) +
             "\" fill=\"#2a7\" fill-opacity=\"0.5\" stroke=\"#063\" stroke-width=\"1.5\"/>\n";
    body_ +=
        "<text x=\"" + fmt(sx(dw.pos.x)) + "\" y=\"" +
        fmt(sy(dw.pos.y) - 0.5 * dw.width * scale_ - 3) +
        "\" font-size=\"10\" text-anchor=\"middle\" font-family=\"sans-serif\" fill=\"#063\">" +
        std::to_string(dw.id) + "</text>\n";
  }
  for (const DroppedRegion& d : r.dropped) {
    std::string path = ring_path(d.outline.outer());
    for (const auto& inner : d.outline.inners()) path += ring_path({inner.begin(), inner.end()});
    body_ += "<path d=\"" + path +
             "\" fill=\"#e33\" fill-opacity=\"0.35\" fill-rule=\"evenodd\" stroke=\"#a00\" "
             "stroke-dasharray=\"4 3\"><title>" +
             map::xml_escape(to_string(d.why)) + "</title></path>\n";
  }
  for (const DroppedDoor& d : r.dropped_doors)
    body_ += "<circle cx=\"" + fmt(sx(d.at.x())) + "\" cy=\"" + fmt(sy(d.at.y())) +
             "\" r=\"5\" fill=\"#e33\"><title>" + map::xml_escape(d.element + ": " + d.why) +
             "</title></circle>\n";
}

std::string ImportSvg::str() const {
  const double w = (view_.max_corner().x() - view_.min_corner().x()) * scale_,
               h = (view_.max_corner().y() - view_.min_corner().y()) * scale_;
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(w) + "\" height=\"" + fmt(h) +
         "\" viewBox=\"0 0 " + fmt(w) + " " + fmt(h) +
         "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" + body_ + "</svg>\n";
}

}  // namespace snav::building
