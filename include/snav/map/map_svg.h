// Draws the global map as SVG: room contours with names and ids, doorway passages, and
// optionally the SDF as an embedded heat-map image. Later layers (paths, routes) add to it.
#pragma once

#include <string>
#include <vector>

#include "snav/map/global_map.h"

namespace snav::map {

/// `s` with XML's five special characters escaped, for SVG text and XML attributes.
std::string xml_escape(const std::string& s);

/// A coordinate or length for SVG: two decimals (a hundredth of a pixel).
std::string svg_number(double v);

/// `pixels` (rows top-down, `channels` bytes each: 1 grey, 3 RGB, 4 RGBA) as a PNG data URI
/// for an SVG <image>.
std::string png_data_uri(const unsigned char* pixels, int width, int height, int channels);

class MapSvg {
 public:
  /// `pixels_per_metre` sets the drawing's scale.
  explicit MapSvg(const GlobalMap& map, double pixels_per_metre = 40.0);

  /// Adds the SDF as a heat map under the contours (PNG embedded as a data URI).
  void add_sdf();
  /// Adds the rooms and doorways (always drawn by `str()` unless already added).
  void add_map();
  /// Adds a polyline in map coordinates.
  void add_polyline(const std::vector<Point>& pts, const std::string& colour, double width_px);
  /// Adds a filled polygon in map coordinates.
  void add_polygon(const Polygon& poly, const std::string& fill, double opacity);
  /// Adds a labelled marker.
  void add_marker(const Point& p, const std::string& colour, const std::string& label);

  /// The whole document.
  std::string str() const;

 private:
  double sx(double x) const;
  double sy(double y) const;
  std::string path_of(const Polygon::ring_type& ring) const;

  const GlobalMap& map_;
  double scale_;
  Box view_;
  std::string body_;
  bool map_added_ = false;
};

}  // namespace snav::map
