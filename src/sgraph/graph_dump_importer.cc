#include "sgraph/graph_dump_importer.h"

#include <cmath>
#include <map>
#include <set>

#include "snav/sgraph/scene_error.h"

namespace snav::sgraph {
namespace {

struct GraphNode {
  Id id = 0;
  std::string type;
  YAML::Node node;
  std::vector<double> info;  // Geometric_info
  std::string name;
  double width = 0;  // 0 = none given
};

std::vector<double> read_floats(const YamlDocument& doc, const YAML::Node& v,
                                const std::string& tag) {
  std::vector<double> out;
  if (!v || v.IsNull()) return out;
  if (!v.IsSequence())
    throw SceneError(doc.where(v), tag, "`fl_value` must be a list of numbers", "");
  for (const YAML::Node& x : v) {
    double f = 0;
    try {
      f = x.as<double>();
    } catch (const YAML::Exception&) {
      throw SceneError(doc.where(x), tag, "`fl_value` holds a non-number '" + x.Scalar() + "'",
                       "give numbers");
    }
    if (!std::isfinite(f) || std::abs(f) > kMaxCoordinate)
      throw SceneError(doc.where(x), tag,
                       "`fl_value` holds a non-finite or huge number (" + x.Scalar() + ")",
                       "give finite numbers in metres");
    out.push_back(f);
  }
  return out;
}

GraphNode read_node(const YamlDocument& doc, const YAML::Node& n) {
  GraphNode g;
  g.node = n;
  g.id = read_id(doc, n, "id", "node");
  const std::string tag = "node " + std::to_string(g.id);
  g.type = read_string_or(doc, n, "type", tag, "");
  for (const YAML::Node& a : read_sequence(doc, n, "attributes", tag, false)) {
    const std::string name = read_string_or(doc, a, "name", tag, "");
    if (name == "Geometric_info") {
      g.info = read_floats(doc, a["fl_value"], tag);
    } else if (name == "name" || name == "label") {
      // A room's name is drawn, reported and matched by queries; other nodes' are unused.
      g.name = g.type == "Finite Room"
                   ? read_name_or(doc, a, "str_value", "room " + std::to_string(g.id), "")
                   : read_string_or(doc, a, "str_value", tag, "");
    } else if (name == "width") {
      const std::vector<double> w = read_floats(doc, a["fl_value"], tag);
      if (!w.empty()) g.width = w.front();
      if (!w.empty() && !(w.front() > 0))
        throw SceneError(doc.where(a), "doorway " + std::to_string(g.id), "width must be positive",
                         "give the clear width in metres");
    }
  }
  return g;
}

void need_info(const YamlDocument& doc, const GraphNode& g, std::size_t n,
               const std::string& what) {
  if (g.info.size() < n)
    throw SceneError(doc.where(g.node), what + " " + std::to_string(g.id),
                     "Geometric_info needs " + std::to_string(n) + " values, has " +
                         std::to_string(g.info.size()),
                     "give Geometric_info with fl_value " +
                         std::string(n == 4 ? "[nx, ny, nz, d]" : "[x, y, 0]"));
}

}  // namespace

LoadedScene import_graph_dump(const YamlDocument& doc) {
  LoadedScene out;
  Scene& s = out.scene;
  s.source = doc.file;
  out.warnings = doc.warnings;

  std::map<Id, GraphNode> nodes;
  std::map<std::string, int> skipped;
  for (const YAML::Node& n : read_sequence(doc, doc.root, "nodes", "graph", true)) {
    GraphNode g = read_node(doc, n);
    if (g.type != "Plane" && g.type != "Finite Room" && g.type != "Doorway") {
      ++skipped[g.type];
      continue;
    }
    const Id id = g.id;
    const int line = doc.line_of(n);
    auto [it, fresh] = nodes.emplace(id, std::move(g));
    if (!fresh)
      throw SceneError(
          {doc.file, line}, "node " + std::to_string(id),
          "duplicate node id (also at line " + std::to_string(doc.line_of(it->second.node)) + ")",
          "give every node its own id");
  }
  for (const auto& [type, count] : skipped)
    out.warnings.push_back(doc.file + ": skipped " + std::to_string(count) + " node(s) of type '" +
                           type + "' (only Plane, Finite Room and Doorway are used)");

  // Undirected adjacency; edge direction in S-Graphs dumps is not consistent.
  std::map<Id, std::set<Id>> adj;
  for (const YAML::Node& e : read_sequence(doc, doc.root, "edges", "graph", false)) {
    const Id a = read_id(doc, e, "origin_node", "edge");
    const Id b = read_id(doc, e, "target_node", "edge");
    adj[a].insert(b);
    adj[b].insert(a);
  }

  auto linked = [&](Id id, const std::string& type) {
    std::vector<const GraphNode*> v;
    for (Id other : adj[id]) {
      auto it = nodes.find(other);
      if (it != nodes.end() && it->second.type == type) v.push_back(&it->second);
    }
    return v;
  };

  for (const auto& [id, g] : nodes) {
    if (g.type != "Finite Room") continue;
    need_info(doc, g, 2, "room");
    Room r;
    r.id = id;
    r.name = g.name;
    r.center = {g.info[0], g.info[1]};
    r.where = doc.where(g.node);
    for (const GraphNode* p : linked(id, "Plane")) {
      need_info(doc, *p, 4, "plane");
      Plane pl{p->id, p->info[0], p->info[1], p->info[2], p->info[3], doc.where(p->node)};
      (std::abs(pl.nx) >= std::abs(pl.ny) ? r.x_planes : r.y_planes).push_back(pl);
    }
    for (const GraphNode* n : linked(id, "Finite Room")) r.neighbour_ids.push_back(n->id);
    s.rooms.push_back(std::move(r));
  }
  for (const auto& [id, g] : nodes) {
    if (g.type != "Doorway") continue;
    need_info(doc, g, 2, "doorway");
    const std::vector<const GraphNode*> rooms = linked(id, "Finite Room");
    if (rooms.size() != 2)
      throw SceneError(doc.where(g.node), "doorway " + std::to_string(id),
                       "has edges to " + std::to_string(rooms.size()) + " rooms, needs exactly 2",
                       "give the doorway one edge to each of its two rooms");
    Doorway d;
    d.id = id;
    d.room1_id = rooms[0]->id;
    d.room2_id = rooms[1]->id;
    d.pos = {g.info[0], g.info[1]};
    d.width = g.width > 0 ? g.width : s.default_door_width;
    d.where = doc.where(g.node);
    s.doorways.push_back(d);
  }
  return out;
}

}  // namespace snav::sgraph
