#include "semantic/semantic_graph.h"

#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace snav::semantic {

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
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(nodes_.size(), inf);
  std::vector<int> parent(nodes_.size(), -1);
  std::vector<char> closed(nodes_.size(), 0);
  using Entry = std::pair<double, int>;  // f, node; ties broken by node index: deterministic
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[s->second] = 0;
  open.emplace(h(s->second), s->second);
  while (!open.empty()) {
    const int n = open.top().second;
    open.pop();
    if (closed[n]) continue;
    closed[n] = 1;
    ++route.expanded;
    if (n == g->second) break;
    for (const auto& [m, c] : nodes_[n].edges) {
      if (closed[m] || !passable(nodes_[m])) continue;
      if (cost[n] + c < cost[m]) {
        cost[m] = cost[n] + c;
        parent[m] = n;
        open.emplace(cost[m] + h(m), m);
      }
    }
  }
  if (!closed[g->second]) return route;
  std::vector<int> chain;
  for (int n = g->second; n != -1; n = parent[n]) chain.push_back(n);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    (nodes_[*it].is_room ? route.rooms : route.doorways).push_back(nodes_[*it].id);
  route.cost = cost[g->second];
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
  if (start_room == goal_room) {  // rooms are convex: the straight line is the way
    route.rooms = {start_room};
    route.cost = dist(start, goal);
    route.status = RouteStatus::Found;
    return route;
  }
  // Nodes: the graph's doorway nodes, plus S and G. Moving from a doorway crosses one of
  // its (allowed) rooms to another unblocked doorway of that room, or to G in the goal room.
  const int S = static_cast<int>(nodes_.size()), G = S + 1;
  auto pos = [&](int n) { return n == S ? start : n == G ? goal : nodes_[n].pos; };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(nodes_.size() + 2, inf);
  std::vector<int> parent(nodes_.size() + 2, -1);
  std::vector<sgraph::Id> via(nodes_.size() + 2, 0);  // the room crossed to reach the node
  std::vector<char> closed(nodes_.size() + 2, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[S] = 0;
  open.emplace(dist(start, goal), S);
  auto relax = [&](int from, int to, sgraph::Id room, double c) {
    if (closed[to] || cost[from] + c >= cost[to]) return;
    cost[to] = cost[from] + c;
    parent[to] = from;
    via[to] = room;
    open.emplace(cost[to] + dist(pos(to), goal), to);
  };
  auto cross = [&](int from, int room_node) {
    const Node& room = nodes_[room_node];
    if (!passable(room)) return;
    for (const auto& [d, unused] : room.edges) {
      (void)unused;
      if (d != from && passable(nodes_[d]))
        relax(from, d, room.id, dist(pos(from), nodes_[d].pos) + settings_.doorway_penalty);
    }
    if (room.id == goal_room) relax(from, G, room.id, dist(pos(from), goal));
  };
  while (!open.empty()) {
    const int n = open.top().second;
    open.pop();
    if (closed[n]) continue;
    closed[n] = 1;
    ++route.expanded;
    if (n == G) break;
    if (n == S) {
      cross(S, s->second);
    } else {
      // Through the doorway: into its room on the other side from the one crossed to get here.
      for (const auto& [r, unused] : nodes_[n].edges) {
        (void)unused;
        if (nodes_[r].id != via[n]) cross(n, r);
      }
    }
  }
  if (!closed[G]) return route;
  std::vector<int> chain;
  for (int n = G; n != S; n = parent[n]) chain.push_back(n);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    if (*it != G) route.doorways.push_back(nodes_[*it].id);
  // Each doorway leads into the room on its other side.
  route.rooms = {start_room};
  for (sgraph::Id d : route.doorways) {
    const map::DoorwayPassage* p = map_.doorway(d);
    route.rooms.push_back(p->room1_id == route.rooms.back() ? p->room2_id : p->room1_id);
  }
  route.cost = cost[G];
  route.status = RouteStatus::Found;
  return route;
}

}  // namespace snav::semantic
