// What an import of a building source found: the scene the other tools load, and an account
// of what was left out and why, for the person who checks it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/map/geometry.h"
#include "snav/sgraph/scene.h"

namespace snav::building {

/// Where the building came from.
enum class SourceKind { BimJson, IsGraphsCsv, Occupancy };
std::string to_string(SourceKind k);

/// A region of the source that did not become a room.
struct DroppedRegion {
  enum class Why {
    OpenToOutside,  // the walls leave it open to the outside of the building
    Sliver,         // thinner than a room (the gap between two faces of one wall)
    TooSmall,       // smaller than the smallest room
    Unreached,      // no doorway reaches it
  };
  Why why = Why::Unreached;
  map::Polygon outline;
  double area = 0;  // m^2
};
std::string to_string(DroppedRegion::Why w);

/// A door of the source that did not become a doorway, and why.
struct DroppedDoor {
  std::string element;  // e.g. "door TAG 1234"
  std::string why;
  map::Point at;
};

struct ImportResult {
  SourceKind kind = SourceKind::BimJson;
  std::string source;                  // the file read
  sgraph::Scene scene;                 // rooms (contours) and doorways, ready to write
  std::vector<DroppedRegion> dropped;  // regions left out of the scene (or kept, see `kept`)
  std::vector<DroppedDoor> dropped_doors;
  std::vector<std::string> notes;      // what a person should know (e.g. ids disagreeing)
};

/// The summary an import prints: rooms (id, name, area), doorways (rooms, width), what was
/// dropped and why, and the notes.
std::string import_summary(const ImportResult& r);
nlohmann::json to_json(const ImportResult& r);

}  // namespace snav::building
