// The summary of a reconstructed map, as text for people and as JSON for programs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "snav/map/global_map.h"
#include "snav/sgraph/scene.h"

namespace snav::harness {

/// Rooms, doorways (and which rooms each joins), free area, bounding box, SDF size.
nlohmann::json map_summary_json(const sgraph::Scene& scene, const map::GlobalMap& map);
/// The same, as a few readable lines.
std::string map_summary_text(const sgraph::Scene& scene, const map::GlobalMap& map);
/// The versions of the software a result depends on: snav, its build, MuJoCo, OMPL, Boost.
nlohmann::json versions_json();
/// Versions and host, for every result document.
nlohmann::json provenance_json();

}  // namespace snav::harness
