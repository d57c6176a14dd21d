// The undirected semantic graph of rooms and doorways (paper §3.1). Room-to-doorway edges
// cost the distance from room centre to doorway centre (or its square, as Eq. 1 writes it)
// plus a doorway penalty p_d. Blocked doorways and forbidden rooms are edits of this graph
// only: no map is rebuilt to replan.
#pragma once

#include <memory>
#include <set>
#include <unordered_map>
#include <vector>

#include "snav/map/global_map.h"
#include "snav/semantic/route.h"

namespace snav::semantic {

class RoomGeodesic;

enum class EdgeCost {
  Euclidean,  // ||p_i - d_i|| + p_d: room centre to doorway
  Squared,    // ||p_i - d_i||^2 + p_d, as the paper's Eq. 1 is written
  Transit     // crossing a room from doorway to doorway costs their distance (+ p_d per doorway);
              // the start and goal rooms are crossed from and to the query's points
};

const char* to_string(EdgeCost c);

struct SemanticSettings {
  EdgeCost edge_cost = EdgeCost::Transit;  // the benchmark's choice (docs/planning.md)
  double doorway_penalty = 0.0;            // p_d, in the units of the edge cost

  void validate() const;  // throws std::invalid_argument
};

class SemanticGraph {
 public:
  /// Builds the graph from the map's rooms and doorways; doorways closed in the scene start
  /// blocked.
  SemanticGraph(const map::GlobalMap& map, const SemanticSettings& settings = {});

  void block_doorway(sgraph::Id door);
  void unblock_doorway(sgraph::Id door);
  void forbid_room(sgraph::Id room);
  void allow_room(sgraph::Id room);
  bool is_blocked(sgraph::Id door) const { return blocked_.count(door) > 0; }
  bool is_forbidden(sgraph::Id room) const { return forbidden_.count(room) > 0; }
  const std::set<sgraph::Id>& blocked_doorways() const { return blocked_; }
  const std::set<sgraph::Id>& forbidden_rooms() const { return forbidden_; }

  /// A* from `start_room` to `goal_room` over rooms and doorways; NoRoute when blocked
  /// doorways or forbidden rooms cut every way (a result, not an error). Throws
  /// std::invalid_argument for an unknown room id.
  Route search(sgraph::Id start_room, sgraph::Id goal_room) const;
  /// The same from the query's points: Transit costs use them in the start and goal rooms;
  /// the centre-based costs ignore them (Eq. 1 is written over room centres).
  Route search(sgraph::Id start_room, const map::Point& start, sgraph::Id goal_room,
               const map::Point& goal) const;

  /// Cost of the edge between a room and one of its doorways.
  double edge_cost(sgraph::Id room, sgraph::Id door) const;
  const SemanticSettings& settings() const { return settings_; }

 private:
  struct Node {
    bool is_room = true;
    sgraph::Id id = 0;
    map::Point pos;
    std::vector<std::pair<int, double>> edges;  // neighbour node index, cost
  };
  const map::GlobalMap& map_;
  SemanticSettings settings_;
  std::vector<Node> nodes_;
  std::unordered_map<sgraph::Id, int> room_node_, door_node_;
  std::set<sgraph::Id> blocked_, forbidden_;
  // The rooms that are not convex, where crossing costs the shortest path inside the room.
  std::unordered_map<sgraph::Id, std::shared_ptr<const RoomGeodesic>> geodesic_;

  /// Distance from a to b crossing `room`: the straight line in a convex room.
  double crossing(sgraph::Id room, const map::Point& a, const map::Point& b) const;

  bool passable(const Node& n) const;
  /// `room` itself; throws std::invalid_argument when the map has no such room.
  sgraph::Id checked_room(sgraph::Id room) const;
  Route search_centres(sgraph::Id start_room, sgraph::Id goal_room) const;
  Route search_transit(sgraph::Id start_room, const map::Point& start, sgraph::Id goal_room,
                       const map::Point& goal) const;
};

}  // namespace snav::semantic
