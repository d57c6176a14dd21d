// A scene written as S-Graphs' own messages: the rooms as a `ros2 topic echo` of RoomsData
// (each room its two x-planes and two y-planes), the doorways in a file of their own, as
// `snav map ROOMS --doorways DOORWAYS` reads them.
#pragma once

#include <string>
#include <vector>

#include "snav/sgraph/scene.h"

namespace snav::building {

struct SgraphsEcho {
  std::string rooms_yaml;          // one RoomsData message, as `ros2 topic echo` prints it
  std::string doorways_yaml;       // a `doorways:` list
  std::vector<std::string> notes;  // one per room the message cannot hold exactly
};

/// The scene in S-Graphs' format. A room of planes keeps its planes; a rectangular contour
/// room (any rotation) becomes exactly its four planes, so the files load back to the same
/// rooms. Any other outline (an L, a room with holes) is written as the planes of its
/// minimum-area bounding rectangle, with a note giving both areas: such a file may not load
/// cleanly (the rectangle can overlap a neighbour).
SgraphsEcho export_sgraphs_echo(const sgraph::Scene& scene);

}  // namespace snav::building
