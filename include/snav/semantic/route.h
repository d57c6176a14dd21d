// The semantic planner's answer (paper Eq. 2): the doorway sequence from start to goal and
// the room set F_R the geometric planner is restricted to.
#pragma once

#include <vector>

#include "snav/sgraph/scene.h"

namespace snav::semantic {

enum class RouteStatus { Found, NoRoute };

struct Route {
  RouteStatus status = RouteStatus::NoRoute;
  std::vector<sgraph::Id> rooms;     // R_s, R_i, ..., R_g in visiting order (F_R)
  std::vector<sgraph::Id> doorways;  // d_k, ..., d_k+n in crossing order
  double cost = 0;                   // sum of edge costs (Eq. 1)
  int expanded = 0;                  // A* node expansions

  bool found() const { return status == RouteStatus::Found; }
};

const char* to_string(RouteStatus s);

}  // namespace snav::semantic
