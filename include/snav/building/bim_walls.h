// The elements of a BIM wall plan: the S-Graphs group's walls JSON (walls and doors as
// boxes, or walls as pairs of faces) and the iS-Graphs CSV (wall surfaces only), read
// strictly into one list.
#pragma once

#include <string>
#include <vector>

#include "snav/map/geometry.h"
#include "snav/sgraph/scene.h"

namespace snav::building {

/// One wall or door of the source. The element starts at `corner` on a face whose outward
/// normal is `normal`, runs along tangent() for `length`, and its box reaches
/// -normal*thickness behind the face. A thickness of 0 is a bare face (a plane).
struct Element {
  enum class Type { Wall, Door };
  Type type = Type::Wall;
  long long tag = 0;
  map::Point corner;             // X-min, Y-min
  double z = 0;                  // Z-min (not the floor height)
  map::Point normal{1, 0};       // unit
  double length = 0;             // metres
  double thickness = 0;          // signed, metres
  sgraph::Id r1 = 0, r2 = 0;     // doors: the two rooms the file says the door joins
  sgraph::SourceLocation where;  // file and line (CSV; 0 for JSON)
  int index = 0;                 // 0-based position in the file's array or rows

  bool is_face() const { return thickness == 0; }
  map::Point tangent() const { return {normal.y(), -normal.x()}; }
  /// "wall TAG 12" or "door TAG 7", for messages.
  std::string label() const;
};

/// The element's box (a closed, corrected polygon). A bare face gets `face_depth` behind it.
map::Polygon element_box(const Element& e, double face_depth = 0.0);
/// The box's centre.
map::Point element_center(const Element& e);

/// Parses BIM walls JSON text (an array of objects with type, TAG, X-min, Y-min, Z-min,
/// X-nor, Y-nor, Length, thickness, and r1, r2 for doors); `name` stands for the file.
/// Throws sgraph::SceneError naming the element (index and TAG) and the field.
std::vector<Element> parse_bim_json(const std::string& text, const std::string& name);

/// Parses an iS-Graphs BIM CSV (header TAG,X-min,Y-min,Z-min,X-nor,Y-nor,Length,thickness;
/// one wall surface a row). Throws sgraph::SceneError with the line.
std::vector<Element> parse_is_graphs_csv(const std::string& text, const std::string& name);

/// Which of the two the text is (JSON when it opens with '[', CSV when its first line is
/// the header); refuses anything else (a YAML scene, an image) with what it looks like.
std::vector<Element> parse_wall_plan(const std::string& text, const std::string& name,
                                     bool* is_csv = nullptr);

/// Reads `path` (a regular file within the input size limit) and parses it as above.
std::vector<Element> read_wall_plan(const std::string& path, bool* is_csv = nullptr);

}  // namespace snav::building
