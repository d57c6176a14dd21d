// Writes a scene in the RoomsData-shaped format the loader reads
// (docs/scene-format.md), numbers in shortest round-trip form, so that loading what it wrote gives the scene.
#pragma once

#include <string>

#include "snav/sgraph/scene.h"

namespace snav::sgraph {

/// The scene as YAML text; `comment` (may be empty) opens the file, one '#' line per line.
std::string scene_to_yaml(const Scene& scene, const std::string& comment = {});

/// The shortest text that reads back as the same double, as the scene files write numbers.
std::string round_trip_number(double v);

}  // namespace snav::sgraph
