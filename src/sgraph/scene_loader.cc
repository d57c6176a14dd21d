#include "snav/sgraph/scene_loader.h"

#include <cstdio>

#include "sgraph/graph_dump_importer.h"
#include "sgraph/scene_checks.h"
#include "snav/sgraph/scene_error.h"
#include "snav/sgraph/yaml_document.h"

namespace snav::sgraph {
namespace {

// The keys of our own format are checked strictly. Rooms and planes are S-Graphs messages,
// whose fields change between its versions: there only a misspelling of a key we read is
// refused, and the other fields (those below, and any other) are ignored.
const std::vector<std::string> kTopKeys = {"header", "default_door_width", "wall_height", "rooms",
                                           "doorways"};
const std::vector<std::string> kRoomKeys = {"id",          "name",        "neighbour_ids",
                                            "room_length", "room_center", "x_planes",
                                            "y_planes",    "contour",     "holes"};
const std::vector<std::string> kRoomForeign = {"header", "cluster_center", "cluster_array",
                                               "planes"};
const std::vector<std::string> kPlaneKeys = {"id", "nx", "ny", "nz", "d"};
const std::vector<std::string> kPlaneForeign = {"header", "plane_orientation", "plane_points",
                                                "data_source", "keyframe_id"};
const std::vector<std::string> kPoseKeys = {"position", "orientation"};
const std::vector<std::string> kHeaderKeys = {"frame_id", "stamp"};
const std::vector<std::string> kDoorwayKeys = {"id",         "room1_id", "room2_id",
                                               "door_pos_w", "width",    "state"};

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// A scene-wide length setting, refused with its line outside [lo, hi] (or (lo, hi)).
double read_setting(const YamlDocument& doc, const YAML::Node& root, const std::string& key,
                    double fallback, double lo, double hi, bool open, const std::string& what) {
  const double v = read_number_or(doc, root, key, "scene", fallback);
  const bool ok = open ? v > lo && v < hi : v >= lo && v <= hi;
  if (!ok)
    throw SceneError(doc.where(root[key]), "scene",
                     "`" + key + "` = " + root[key].Scalar() + " m is out of range " +
                         (open ? "(" : "[") + shortest(lo) + ", " + shortest(hi) +
                         (open ? ")" : "]") + " m",
                     "give " + what + " in metres");
  return v;
}

std::vector<Plane> read_planes(const YamlDocument& doc, const YAML::Node& room_node,
                               const std::string& key, const std::string& element) {
  std::vector<Plane> planes;
  for (const YAML::Node& pn : read_sequence(doc, room_node, key, element, false)) {
    Plane p;
    p.id = read_id(doc, pn, "id", element + " " + key);
    const std::string tag = element + " plane " + std::to_string(p.id);
    check_keys(doc, pn, tag, kPlaneKeys, UnknownKeys::RefuseTypos, kPlaneForeign);
    p.nx = read_number(doc, pn, "nx", tag);
    p.ny = read_number(doc, pn, "ny", tag);
    p.nz = read_number_or(doc, pn, "nz", tag, 0.0);
    p.d = read_number(doc, pn, "d", tag);
    p.where = doc.where(pn);
    planes.push_back(p);
  }
  return planes;
}

// An outline: a list of [x, y] corners, at least three.
std::vector<Vec2> read_outline(const YamlDocument& doc, const YAML::Node& list,
                               const std::string& element) {
  if (!list.IsSequence())
    throw SceneError(doc.where(list), element, "an outline must be a list of [x, y] corners",
                     "write it as `[[x0, y0], [x1, y1], [x2, y2], ...]`");
  std::vector<Vec2> pts;
  for (const YAML::Node& c : list) {
    if (!c.IsSequence() || c.size() != 2)
      throw SceneError(doc.where(c), element, "a corner is not a pair [x, y]",
                       "write each corner as `[x, y]`, in metres");
    // Read in place: a node assigned into a map of its own would merge the whole
    // document's node set into that map's, once per corner (quadratic in the corners).
    pts.push_back({read_number_value(doc, c[0], "x", element + " corner"),
                   read_number_value(doc, c[1], "y", element + " corner")});
  }
  if (pts.size() < 3)
    throw SceneError(doc.where(list), element,
                     "an outline has " + std::to_string(pts.size()) + " corners, fewer than 3",
                     "list at least three corners, in order around the outline");
  return pts;
}

Room read_room(const YamlDocument& doc, const YAML::Node& rn) {
  Room r;
  r.id = read_id(doc, rn, "id", "room");
  const std::string tag = "room " + std::to_string(r.id);
  r.where = doc.where(rn);
  check_keys(doc, rn, tag, kRoomKeys, UnknownKeys::RefuseTypos, kRoomForeign);
  r.name = read_name_or(doc, rn, "name", tag, "");
  for (const YAML::Node& n : read_sequence(doc, rn, "neighbour_ids", tag, false)) {
    try {
      r.neighbour_ids.push_back(n.as<Id>());
    } catch (const YAML::Exception&) {
      throw SceneError(doc.where(n), tag, "neighbour_ids holds a non-integer", "list room ids");
    }
  }
  if (rn["room_length"]) r.length = read_xy(doc, rn, "room_length", tag);
  if (rn["contour"] && !rn["contour"].IsNull()) {
    r.contour = read_outline(doc, rn["contour"], tag + " contour");
    for (const YAML::Node& h : read_sequence(doc, rn, "holes", tag, false))
      r.holes.push_back(read_outline(doc, h, tag + " hole"));
  } else if (rn["holes"] && !rn["holes"].IsNull()) {
    throw SceneError(doc.where(rn["holes"]), tag, "has `holes` but no `contour`",
                     "give the room's outline as `contour:`, or drop `holes:`");
  }
  YAML::Node center = rn["room_center"];
  if (r.has_contour() && !center) {
    r.center_given = false;  // the map picks a point inside the outline
  } else {
    if (!center || !center.IsMap())
      throw SceneError(doc.where(rn), tag, "missing field `room_center` (a Pose)",
                       "add `room_center: {position: {x: .., y: .., z: 0}}`");
    check_keys(doc, center, tag + " room_center", kPoseKeys, UnknownKeys::RefuseTypos);
    r.center = read_xy(doc, center, "position", tag + " room_center");
  }
  r.x_planes = read_planes(doc, rn, "x_planes", tag);
  r.y_planes = read_planes(doc, rn, "y_planes", tag);
  return r;
}

Doorway read_doorway(const YamlDocument& doc, const YAML::Node& dn, double default_width) {
  Doorway d;
  d.id = read_id(doc, dn, "id", "doorway");
  const std::string tag = "doorway " + std::to_string(d.id);
  d.where = doc.where(dn);
  check_keys(doc, dn, tag, kDoorwayKeys);
  d.room1_id = read_id(doc, dn, "room1_id", tag);
  d.room2_id = read_id(doc, dn, "room2_id", tag);
  d.pos = read_xy(doc, dn, "door_pos_w", tag);
  d.width = read_number_or(doc, dn, "width", tag, default_width);
  const std::string state = read_string_or(doc, dn, "state", tag, "open");
  if (state == "open") {
    d.state = DoorState::Open;
  } else if (state == "closed") {
    d.state = DoorState::Closed;
  } else {
    throw SceneError(doc.where(dn["state"]), tag, "unknown state '" + state + "'",
                     "use `open` or `closed`");
  }
  return d;
}

std::vector<Doorway> read_doorways(const YamlDocument& doc, const YAML::Node& list,
                                   double default_width) {
  std::vector<Doorway> doors;
  for (const YAML::Node& dn : list) doors.push_back(read_doorway(doc, dn, default_width));
  return doors;
}

LoadedScene from_rooms_document(const YamlDocument& doc) {
  LoadedScene out;
  Scene& s = out.scene;
  s.source = doc.file;
  const YAML::Node& root = doc.root;
  check_keys(doc, root, "scene", kTopKeys);
  if (root["header"] && root["header"].IsMap()) {
    check_keys(doc, root["header"], "header", kHeaderKeys, UnknownKeys::RefuseTypos);
    s.frame_id = read_name_or(doc, root["header"], "frame_id", "header", "map");
  }
  s.default_door_width = read_setting(doc, root, "default_door_width", 0.9, kMinDoorWidth,
                                      kMaxDoorWidth, false, "the usual clear width of a doorway");
  s.wall_height = read_setting(doc, root, "wall_height", 2.5, kMinWallHeight, kMaxWallHeight, true,
                               "the height of the walls");
  for (const YAML::Node& rn : read_sequence(doc, root, "rooms", "scene", true))
    s.rooms.push_back(read_room(doc, rn));
  s.doorways = read_doorways(doc, read_sequence(doc, root, "doorways", "scene", false),
                             s.default_door_width);
  out.warnings = doc.warnings;
  return out;
}

LoadedScene from_document(const YamlDocument& doc) {
  if (doc.root["nodes"]) return import_graph_dump(doc);
  if (doc.root["rooms"]) return from_rooms_document(doc);
  throw SceneError({doc.file, doc.line_offset + 1}, "",
                   "neither a RoomsData scene (`rooms:`) nor a Graph dump (`nodes:`)",
                   "see docs/scene-format.md for the accepted shapes");
}

}  // namespace

LoadedScene parse_scene(const std::string& text, const std::string& name) {
  LoadedScene out = from_document(parse_last_document(text, name));
  check_scene_fields(out.scene);
  return out;
}

LoadedScene load_scene(const std::string& path, const std::string& doorways_path) {
  LoadedScene out = from_document(read_last_document(path));
  if (!doorways_path.empty()) {
    const YamlDocument ddoc = read_last_document(doorways_path);
    YAML::Node list = ddoc.root["doorways"];
    if (!list)
      throw SceneError({doorways_path, ddoc.line_offset + 1}, "", "no `doorways:` list in the file",
                       "write the doorways under a top-level `doorways:` key");
    if (!out.scene.doorways.empty())
      out.warnings.push_back(path + ": its " + std::to_string(out.scene.doorways.size()) +
                             " doorways are replaced by those of " + doorways_path);
    out.scene.doorways =
        read_doorways(ddoc, read_sequence(ddoc, ddoc.root, "doorways", "file", true),
                      out.scene.default_door_width);
    out.warnings.insert(out.warnings.end(), ddoc.warnings.begin(), ddoc.warnings.end());
  }
  check_scene_fields(out.scene);
  return out;
}

}  // namespace snav::sgraph
