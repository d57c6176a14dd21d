// An occupancy map imported as a scene: its rooms segmented (room_segmentation.h), each
// room's cells traced to an outline in the map frame, obstacles inside it as holes, and a
// doorway wherever two rooms meet through a door-wide opening.
#pragma once

#include <map>
#include <string>

#include "snav/building/import_result.h"
#include "snav/building/occupancy_map.h"
#include "snav/building/room_segmentation.h"

namespace snav::building {

/// The scene of a segmentation of `map`. Rooms (ids 1..n, in the segmentation's reading
/// order; contours traced along the cells and simplified by Douglas-Peucker at 0.75 cell as
/// far as they stay valid polygons, obstacles inside as holes, centre left to the map) are
/// pulled back from each other by a cell where they touch, so that neighbours are parted by
/// a thin gap as by a wall, and cut straight across each doorway 2.5 cells from its line.
/// Each doorway (ids 1001, 1002, ...) sits in that gap, as wide as its opening where that fits
/// both rooms' cut edges (else narrowed, with a note; left out, as a dropped door, when the
/// map would refuse it). The scene builds into a map::GlobalMap.
ImportResult import_segmentation(const OccupancyMap& map, const Segmentation& seg,
                                 const SegmentationSettings& settings);

/// load_occupancy_map, segment_rooms, import_segmentation. Throws sgraph::SceneError for a
/// map it refuses and std::invalid_argument for invalid settings.
ImportResult import_occupancy(const std::string& yaml_path, const SegmentationSettings& settings);

/// The import drawn over the map's image (grey: free light, occupied black, unknown mid),
/// placed by the map's origin and yaw; rooms labelled at `label_at` (by id) where given.
std::string occupancy_import_svg(const ImportResult& result, const OccupancyMap& map,
                                 const std::map<sgraph::Id, map::Point>& label_at = {});

}  // namespace snav::building
