#include "sgraph/scene_loader.h"

#include "sgraph/graph_dump_importer.h"
#include "sgraph/scene_checks.h"
#include "sgraph/scene_error.h"
#include "sgraph/yaml_document.h"

namespace snav::sgraph {
namespace {

std::vector<Plane> read_planes(const YamlDocument& doc, const YAML::Node& room_node,
                               const std::string& key, const std::string& element) {
  std::vector<Plane> planes;
  for (const YAML::Node& pn : read_sequence(doc, room_node, key, element, false)) {
    Plane p;
    p.id = read_id(doc, pn, "id", element + " " + key);
    const std::string tag = element + " plane " + std::to_string(p.id);
    p.nx = read_number(doc, pn, "nx", tag);
    p.ny = read_number(doc, pn, "ny", tag);
    p.nz = read_number_or(doc, pn, "nz", tag, 0.0);
    p.d = read_number(doc, pn, "d", tag);
    p.where = doc.where(pn);
    planes.push_back(p);
  }
  return planes;
}

Room read_room(const YamlDocument& doc, const YAML::Node& rn) {
  Room r;
  r.id = read_id(doc, rn, "id", "room");
  const std::string tag = "room " + std::to_string(r.id);
  r.where = doc.where(rn);
  r.name = read_string_or(doc, rn, "name", tag, "");
  for (const YAML::Node& n : read_sequence(doc, rn, "neighbour_ids", tag, false)) {
    try {
      r.neighbour_ids.push_back(n.as<Id>());
    } catch (const YAML::Exception&) {
      throw SceneError(doc.where(n), tag, "neighbour_ids holds a non-integer", "list room ids");
    }
  }
  if (rn["room_length"]) r.length = read_xy(doc, rn, "room_length", tag);
  YAML::Node center = rn["room_center"];
  if (!center || !center.IsMap())
    throw SceneError(doc.where(rn), tag, "missing field `room_center` (a Pose)",
                     "add `room_center: {position: {x: .., y: .., z: 0}}`");
  r.center = read_xy(doc, center, "position", tag + " room_center");
  r.x_planes = read_planes(doc, rn, "x_planes", tag);
  r.y_planes = read_planes(doc, rn, "y_planes", tag);
  return r;
}

Doorway read_doorway(const YamlDocument& doc, const YAML::Node& dn, double default_width) {
  Doorway d;
  d.id = read_id(doc, dn, "id", "doorway");
  const std::string tag = "doorway " + std::to_string(d.id);
  d.where = doc.where(dn);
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
  if (root["header"] && root["header"].IsMap())
    s.frame_id = read_string_or(doc, root["header"], "frame_id", "header", "map");
  s.default_door_width = read_number_or(doc, root, "default_door_width", "scene", 0.9);
  s.wall_height = read_number_or(doc, root, "wall_height", "scene", 2.5);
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
                   "see shared/spec/sgraph-scene.md for the accepted shapes");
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
