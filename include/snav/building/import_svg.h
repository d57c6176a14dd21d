// Draws an import over its source, for a person to check: the source underneath (wall and
// door boxes, or the occupancy image), the rooms found, their doorways, and what was left out.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "snav/building/import_result.h"
#include "snav/map/geometry.h"

namespace snav::building {

class ImportSvg {
 public:
  /// `view` is the part of the plane drawn (map frame, metres).
  ImportSvg(const map::Box& view, double pixels_per_metre = 40.0);

  /// The source underneath: filled polygons (walls grey, doors brown...).
  void add_source_polygons(const std::vector<map::Polygon>& polys, const std::string& fill);
  /// The source underneath: an image (PNG data URI, see map::png_data_uri) whose lower-left
  /// corner lies at `origin`, `width` x `height` metres, turned by `yaw` about `origin`.
  void add_source_image(const std::string& data_uri, const map::Point& origin, double width,
                        double height, double yaw);
  /// The rooms (outlines with id and area, the label at `label_at` where given, else at a
  /// point found inside), doorways (a circle as wide as the opening, with its id) and
  /// left-out regions (red, with the reason).
  void add_result(const ImportResult& r, const std::map<sgraph::Id, map::Point>& label_at = {});

  std::string str() const;

 private:
  double sx(double x) const;
  double sy(double y) const;
  std::string ring_path(const std::vector<map::Point>& ring) const;

  map::Box view_;
  double scale_;
  std::string body_;
};

}  // namespace snav::building
