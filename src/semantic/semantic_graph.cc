#include "snav/semantic/semantic_graph.h"

#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "semantic/room_geodesic.h"

namespace snav::semantic {

namespace {

struct SearchTree {
  std::vector<double> cost;
  std::vector<int> parent;
  bool reached = false;
  int expanded = 0;
};

// A* over nodes 0..n-1 from `start` until `goal` is closed. `expand(node, relax)` offers
// each neighbour through relax(to, edge_cost), which returns true when it improved `to`.
// Ties in the queue break by node index: the search is deterministic.
template <typename Heuristic, typename Expand>
SearchTree best_first(std::size_t n, int start, int goal, Heuristic h, Expand expand) {
  SearchTree t;
  t.cost.assign(n, std::numeric_limits<double>::infinity());
  t.parent.assign(n, -1);
  std::vector<char> closed(n, 0);
  using Entry = std::pair<double, int>;  // f, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  t.cost[start] = 0;
  open.emplace(h(start), start);
  while (!open.empty()) {
    const int node = open.top().second;
    open.pop();
    if (closed[node]) continue;
    closed[node] = 1;
    ++t.expanded;
    if (node == goal) {
      t.reached = true;
      break;
    }
    expand(node, [&](int to, double c) {
      if (closed[to] || t.cost[node] + c >= t.cost[to]) return false;
      t.cost[to] = t.cost[node] + c;
      t.parent[to] = node;
      open.emplace(t.cost[to] + h(to), to);
      return true;
    });
  }
  return t;
}

}  // namespace

const char* to_string(RouteStatus s) { return s == RouteStatus::Found ? "Found" : "NoRoute"; }

const char* to_string(EdgeCost c) {
  switch (c) {
    case EdgeCost::Euclidean:
      return "euclidean";
    case EdgeCost::Squared:
      return "squared";
    case EdgeCost::Transit:
      return "transit";
  }
  return "?";
}

void SemanticSettings::validate() const {
  if (!std::isfinite(doorway_penalty) || doorway_penalty < 0)
    throw std::invalid_argument("semantic setting doorway_penalty = " +
                                std::to_string(doorway_penalty) + ": must be a finite number >= 0");
}

SemanticGraph::SemanticGraph(const map::GlobalMap& map, const SemanticSettings& settings)
    : map_(map), settings_(settings) {
  settings_.validate();
  for (const map::RoomContour& r : map.rooms()) {
    room_node_[r.id] = static_cast<int>(nodes_.size());
    nodes_.push_back({true, r.id, r.center, {}});
    if (!r.convex) geodesic_[r.id] = std::make_shared<const RoomGeodesic>(r);
  }
  for (const map::DoorwayPassage& d : map.doorways()) {
    const int dn = static_cast<int>(nodes_.size());
    door_node_[d.id] = dn;
    nodes_.push_back({false, d.id, d.center, {}});
    for (sgraph::Id rid : {d.room1_id, d.room2_id}) {
      const int rn = room_node_.at(rid);
      const double c = edge_cost(rid, d.id);
      nodes_[rn].edges.emplace_back(dn, c);
      nodes_[dn].edges.emplace_back(rn, c);
    }
    if (!d.open) blocked_.insert(d.id);
  }
}

double SemanticGraph::edge_cost(sgraph::Id room, sgraph::Id door) const {
  const map::Point& p = map_.room(room)->center;
  const map::Point& d = map_.doorway(door)->center;
  const double dist = std::hypot(p.x() - d.x(), p.y() - d.y());
  return (settings_.edge_cost == EdgeCost::Squared ? dist * dist : dist) +
         settings_.doorway_penalty;
}

double SemanticGraph::crossing(sgraph::Id room, const map::Point& a, const map::Point& b) const {
  const auto it = geodesic_.find(room);
  if (it == geodesic_.end()) return std::hypot(a.x() - b.x(), a.y() - b.y());
  return it->second->distance(a, b);
}

Route SemanticGraph::search(sgraph::Id start_room, sgraph::Id goal_room) const {
  if (settings_.edge_cost == EdgeCost::Transit)
    return search_transit(start_room, nodes_.at(room_node_.at(start_room)).pos, goal_room,
                          nodes_.at(room_node_.at(goal_room)).pos);
  return search_centres(start_room, goal_room);
}

Route SemanticGraph::search(sgraph::Id start_room, const map::Point& start, sgraph::Id goal_room,
                            const map::Point& goal) const {
  if (settings_.edge_cost == EdgeCost::Transit)
    return search_transit(start_room, start, goal_room, goal);
  return search_centres(start_room, goal_room);
}

void SemanticGraph::block_doorway(sgraph::Id door) {
  if (!door_node_.count(door))
    throw std::invalid_argument("no doorway " + std::to_string(door) + " in the map");
  blocked_.insert(door);
}
void SemanticGraph::unblock_doorway(sgraph::Id door) { blocked_.erase(door); }
void SemanticGraph::forbid_room(sgraph::Id room) {
  if (!room_node_.count(room))
    throw std::invalid_argument("no room " + std::to_string(room) + " in the map");
  forbidden_.insert(room);
}
void SemanticGraph::allow_room(sgraph::Id room) { forbidden_.erase(room); }

sgraph::Id SemanticGraph::checked_room(sgraph::Id room) const {
  if (!room_node_.count(room))
    throw std::invalid_argument("no room " + std::to_string(room) + " in the map");
  return room;
}

bool SemanticGraph::passable(const Node& n) const {
  return n.is_room ? !forbidden_.count(n.id) : !blocked_.count(n.id);
}

Route SemanticGraph::search_centres(sgraph::Id start_room, sgraph::Id goal_room) const {
  const auto s = room_node_.find(checked_room(start_room)),
             g = room_node_.find(checked_room(goal_room));
  Route route;
  if (!passable(nodes_[s->second]) || !passable(nodes_[g->second])) return route;

  // Straight-line distance is admissible for Euclidean edges (each edge is at least the
  // distance between its ends); squared edges get no heuristic (Dijkstra).
  const map::Point goal_pos = nodes_[g->second].pos;
  auto h = [&](int n) {
    if (settings_.edge_cost == EdgeCost::Squared) return 0.0;
    return std::hypot(nodes_[n].pos.x() - goal_pos.x(), nodes_[n].pos.y() - goal_pos.y());
  };
  const SearchTree t = best_first(nodes_.size(), s->second, g->second, h, [&](int n, auto&& relax) {
    for (const auto& [m, c] : nodes_[n].edges)
      if (passable(nodes_[m])) relax(m, c);
  });
  route.expanded = t.expanded;
  if (!t.reached) return route;
  std::vector<int> chain;
  for (int n = g->second; n != -1; n = t.parent[n]) chain.push_back(n);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    (nodes_[*it].is_room ? route.rooms : route.doorways).push_back(nodes_[*it].id);
  route.cost = t.cost[g->second];
  route.status = RouteStatus::Found;
  return route;
}

Route SemanticGraph::search_transit(sgraph::Id start_room, const map::Point& start,
                                    sgraph::Id goal_room, const map::Point& goal) const {
  const auto s = room_node_.find(checked_room(start_room)),
             g = room_node_.find(checked_room(goal_room));
  Route route;
  if (!passable(nodes_[s->second]) || !passable(nodes_[g->second])) return route;
  auto dist = [](const map::Point& a, const map::Point& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
  };
  if (start_room == goal_room && !geodesic_.count(start_room)) {
    // A convex room: the straight line is the way (nothing is shorter). Around the corner of
    // an L-shaped room, a way through the next room may be shorter: that is searched.
    route.rooms = {start_room};
    route.cost = dist(start, goal);
    route.status = RouteStatus::Found;
    return route;
  }
  // Nodes: the graph's doorway nodes, plus S and G. Moving from a doorway crosses one of
  // its (allowed) rooms to another unblocked doorway of that room, or to G in the goal room.
  const int S = static_cast<int>(nodes_.size()), G = S + 1;
  auto pos = [&](int n) { return n == S ? start : n == G ? goal : nodes_[n].pos; };
  std::vector<sgraph::Id> via(nodes_.size() + 2, 0);  // the room crossed to reach the node
  auto cross = [&](int from, int room_node, auto&& relax) {
    const Node& room = nodes_[room_node];
    if (!passable(room)) return;
    for (const auto& [d, unused] : room.edges) {
      (void)unused;
      if (d != from && passable(nodes_[d]) &&
          relax(d, crossing(room.id, pos(from), nodes_[d].pos) + settings_.doorway_penalty))
        via[d] = room.id;
    }
    if (room.id == goal_room && relax(G, crossing(room.id, pos(from), goal))) via[G] = room.id;
  };
  const SearchTree t = best_first(
      nodes_.size() + 2, S, G, [&](int n) { return dist(pos(n), goal); },
      [&](int n, auto&& relax) {
        if (n == S) {
          cross(S, s->second, relax);
          return;
        }
        // Through the doorway: into its room on the other side from the one crossed to get here.
        for (const auto& [r, unused] : nodes_[n].edges) {
          (void)unused;
          if (nodes_[r].id != via[n]) cross(n, r, relax);
        }
      });
  route.expanded = t.expanded;
  if (!t.reached) return route;
  std::vector<int> chain;
  for (int n = G; n != S; n = t.parent[n]) chain.push_back(n);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    if (*it != G) route.doorways.push_back(nodes_[*it].id);
  // Each doorway leads into the room on its other side.
  route.rooms = {start_room};
  for (sgraph::Id d : route.doorways) {
    const map::DoorwayPassage* p = map_.doorway(d);
    route.rooms.push_back(p->room1_id == route.rooms.back() ? p->room2_id : p->room1_id);
  }
  route.cost = t.cost[G];
  route.status = RouteStatus::Found;
  return route;
}

}  // namespace snav::semantic
