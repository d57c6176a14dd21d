#include "snav/map/map_svg.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "snav/sgraph/text.h"

namespace snav::map {

std::string svg_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

namespace {

std::string fmt(double v) { return svg_number(v); }

std::string base64(const std::vector<unsigned char>& in) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const unsigned v = (unsigned(in[i]) << 16) |
                       (i + 1 < in.size() ? unsigned(in[i + 1]) << 8 : 0) |
                       (i + 2 < in.size() ? unsigned(in[i + 2]) : 0);
    out += tbl[(v >> 18) & 63];
    out += tbl[(v >> 12) & 63];
    out += i + 1 < in.size() ? tbl[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? tbl[v & 63] : '=';
  }
  return out;
}

}  // namespace

std::string png_data_uri(const unsigned char* pixels, int width, int height, int channels) {
  std::vector<unsigned char> png;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        auto* out = static_cast<std::vector<unsigned char>*>(ctx);
        out->insert(out->end(), static_cast<unsigned char*>(data),
                    static_cast<unsigned char*>(data) + size);
      },
      &png, width, height, channels, pixels, width * channels);
  return "data:image/png;base64," + base64(png);
}

std::string xml_escape(const std::string& s) {
  // U+FFFD stands for what XML 1.0 cannot hold (C0 controls, U+FFFE, U+FFFF, bytes that
  // are not UTF-8) and for DEL and C1 controls (allowed, but terminal escapes), so that a
  // hostile name never makes the file unparseable. Tabs and line breaks are written as
  // references: an attribute value keeps them.
  static const char* kReplacement = "\xef\xbf\xbd";
  std::string o;
  o.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t n = sgraph::decode_utf8(s, i, cp);
    if (n == 0) {
      o += kReplacement;
      ++i;
      continue;
    }
    switch (cp) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&apos;";
        break;
      case '\t':
        o += "&#9;";
        break;
      case '\n':
        o += "&#10;";
        break;
      case '\r':
        o += "&#13;";
        break;
      default:
        if (sgraph::is_control(cp) || cp == 0xfffe || cp == 0xffff)
          o += kReplacement;
        else
          o.append(s, i, n);
    }
    i += n;
  }
  return o;
}

MapSvg::MapSvg(const GlobalMap& map, double ppm) : map_(map), scale_(ppm) {
  const double m = 0.5;
  view_ = Box(Point(map.bounds().min_corner().x() - m, map.bounds().min_corner().y() - m),
              Point(map.bounds().max_corner().x() + m, map.bounds().max_corner().y() + m));
}

double MapSvg::sx(double x) const { return (x - view_.min_corner().x()) * scale_; }
double MapSvg::sy(double y) const { return (view_.max_corner().y() - y) * scale_; }  // y up

std::string MapSvg::path_of(const Polygon::ring_type& ring) const {
  std::string d;
  for (std::size_t k = 0; k < ring.size(); ++k)
    d += (k ? " L" : "M") + fmt(sx(ring[k].x())) + "," + fmt(sy(ring[k].y()));
  return d + " Z";
}

void MapSvg::add_sdf() {
  const SignedDistanceField& f = map_.sdf();
  const int w = static_cast<int>(f.width()), h = static_cast<int>(f.height());
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3);
  float hi = 0.0f;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) hi = std::max(hi, f.cell(i, j));
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const float v = f.cell(i, j);
      unsigned char* px =
          &rgb[(static_cast<std::size_t>(h - 1 - j) * w + i) * 3];  // image rows top-down
      if (v <= 0) {
        px[0] = px[1] = px[2] = 90;
      } else {
        const float t = hi > 0 ? v / hi : 0;  // blue near walls, yellow far
        px[0] = static_cast<unsigned char>(40 + 215 * t);
        px[1] = static_cast<unsigned char>(60 + 180 * t);
        px[2] = static_cast<unsigned char>(200 - 170 * t);
      }
    }
  }
  const double x0 = f.origin().x() - 0.5 * f.resolution();
  const double y1 = f.origin().y() + (h - 0.5) * f.resolution();
  body_ += "<image x=\"" + fmt(sx(x0)) + "\" y=\"" + fmt(sy(y1)) + "\" width=\"" +
           fmt(w * f.resolution() * scale_) + "\" height=\"" + fmt(h * f.resolution() * scale_) +
           "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" opacity=\"0.85\" "
           "href=\"" +
           png_data_uri(rgb.data(), w, h, 3) + "\"/>\n";
}

void MapSvg::add_map() {
  map_added_ = true;
  for (const RoomContour& r : map_.rooms()) {
    std::string d = path_of(r.polygon.outer());
    for (const auto& inner : r.polygon.inners()) d += " " + path_of(inner);  // columns
    body_ += "<path d=\"" + d + "\" fill=\"" + (r.corridor ? "#dfe8f0" : "#f3efe4") +
             "\" fill-opacity=\"0.55\" fill-rule=\"evenodd\" stroke=\"#333\" "
             "stroke-width=\"2\"/>\n";
  }
  for (const DoorwayPassage& d : map_.doorways()) {
    body_ += "<path d=\"" + path_of(d.polygon.outer()) + "\" fill=\"" +
             (d.open ? "#7cc47c" : "#d9534f") + "\" stroke=\"none\"/>\n";
    body_ += "<text x=\"" + fmt(sx(d.center.x())) + "\" y=\"" + fmt(sy(d.center.y()) - 6) +
             "\" font-size=\"10\" text-anchor=\"middle\" fill=\"#1d5e1d\">d" +
             std::to_string(d.id) + "</text>\n";
  }
  for (const RoomContour& r : map_.rooms()) {
    const std::string label = r.name.empty() ? "room " + std::to_string(r.id) : r.name;
    body_ +=
        "<text x=\"" + fmt(sx(r.center.x())) + "\" y=\"" + fmt(sy(r.center.y())) +
        "\" font-size=\"14\" font-family=\"sans-serif\" text-anchor=\"middle\" fill=\"#222\">" +
        xml_escape(label) + "</text>\n";
    body_ +=
        "<text x=\"" + fmt(sx(r.center.x())) + "\" y=\"" + fmt(sy(r.center.y()) + 14) +
        "\" font-size=\"10\" font-family=\"sans-serif\" text-anchor=\"middle\" fill=\"#555\">id " +
        std::to_string(r.id) + "</text>\n";
  }
}

void MapSvg::add_polyline(const std::vector<Point>& pts, const std::string& colour,
                          double width_px) {
  std::string d;
  for (std::size_t k = 0; k < pts.size(); ++k)
    d += (k ? " " : "") + fmt(sx(pts[k].x())) + "," + fmt(sy(pts[k].y()));
  body_ += "<polyline points=\"" + d + "\" fill=\"none\" stroke=\"" + colour +
           "\" stroke-width=\"" + fmt(width_px) + "\" stroke-linejoin=\"round\"/>\n";
}

void MapSvg::add_polygon(const Polygon& poly, const std::string& fill, double opacity) {
  body_ += "<path d=\"" + path_of(poly.outer()) + "\" fill=\"" + fill + "\" fill-opacity=\"" +
           fmt(opacity) + "\" stroke=\"none\"/>\n";
}

void MapSvg::add_marker(const Point& p, const std::string& colour, const std::string& label) {
  body_ += "<circle cx=\"" + fmt(sx(p.x())) + "\" cy=\"" + fmt(sy(p.y())) + "\" r=\"5\" fill=\"" +
           colour + "\"/>\n";
  if (!label.empty())
    body_ += "<text x=\"" + fmt(sx(p.x()) + 7) + "\" y=\"" + fmt(sy(p.y()) - 7) +
             "\" font-size=\"11\" font-family=\"sans-serif\" fill=\"" + colour + "\">" +
             xml_escape(label) + "</text>\n";
}

std::string MapSvg::str() const {
  const double w = (view_.max_corner().x() - view_.min_corner().x()) * scale_;
  const double h = (view_.max_corner().y() - view_.min_corner().y()) * scale_;
  std::string head = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(w) +
                     "\" height=\"" + fmt(h) + "\" viewBox=\"0 0 " + fmt(w) + " " + fmt(h) +
                     "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#bbb\"/>\n";
  std::string body = body_;
  if (!map_added_) {
    MapSvg copy = *this;
    copy.add_map();
    body = copy.body_;
  }
  return head + body + "</svg>\n";
}

}  // namespace snav::map
