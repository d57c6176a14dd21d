// The global map S-Nav plans on (paper §3.4): room contours, doorway passages, their union
// (the free space), a signed distance field, and point queries.
#pragma once

#include <boost/geometry/index/rtree.hpp>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

#include "snav/map/doorway_passage.h"
#include "snav/map/map_settings.h"
#include "snav/map/room_contour.h"
#include "snav/map/signed_distance_field.h"
#include "snav/sgraph/scene.h"

namespace snav::map {

class GlobalMap {
 public:
  /// Reconstructs the map from a loaded scene. Throws sgraph::SceneError for geometric
  /// refusals (unclosed room, centre outside, overlapping rooms, misplaced doorway) and
  /// std::invalid_argument for bad settings. Closed doorways get a passage but are left out
  /// of the free space and the SDF.
  static GlobalMap build(const sgraph::Scene& scene, const MapSettings& settings = {});

  const std::vector<RoomContour>& rooms() const { return rooms_; }
  const std::vector<DoorwayPassage>& doorways() const { return doorways_; }
  const MultiPolygon& free_space() const { return free_; }
  double free_area() const { return free_area_; }
  /// Bounding box of the free space (without the SDF margin).
  const Box& bounds() const { return bounds_; }
  const SignedDistanceField& sdf() const { return sdf_; }
  const MapSettings& settings() const { return settings_; }

  /// By id, or nullptr; constant time.
  const RoomContour* room(sgraph::Id id) const;
  const DoorwayPassage* doorway(sgraph::Id id) const;
  /// The doorways of a room (open or closed), in the scene's order; empty for an unknown id.
  std::vector<const DoorwayPassage*> doorways_of(sgraph::Id room) const;

  /// The room whose contour covers `p` (boundary included; the lowest id where two touch).
  std::optional<sgraph::Id> room_at(const Point& p) const;
  /// The doorway passage that covers `p`, for points between rooms.
  std::optional<sgraph::Id> doorway_at(const Point& p) const;
  /// Whether `p` is in the free space (boundary included).
  bool is_free(const Point& p) const;
  /// The free space without some doorways and rooms (for optima under semantic edits).
  MultiPolygon free_space_excluding(const std::set<sgraph::Id>& doorways,
                                    const std::set<sgraph::Id>& rooms) const;
  /// Exact distance from `p` to the nearest wall (free-space boundary), signed: positive
  /// in free space, negative outside.
  double wall_distance(const Point& p) const;
  /// Whether a disc of radius `r` centred at `p` lies in the free space (exact).
  bool disc_fits(const Point& p, double r) const;

 private:
  using BoxEntry = std::pair<Box, std::size_t>;
  using BoxTree = boost::geometry::index::rtree<BoxEntry, boost::geometry::index::quadratic<16>>;
  using SegmentTree = boost::geometry::index::rtree<Segment, boost::geometry::index::rstar<16>>;

  MapSettings settings_;
  std::vector<RoomContour> rooms_;
  std::vector<DoorwayPassage> doorways_;
  MultiPolygon free_;
  double free_area_ = 0;
  Box bounds_;
  SignedDistanceField sdf_;
  BoxTree room_index_, door_index_, free_index_;
  std::unordered_map<sgraph::Id, std::size_t> room_by_id_, door_by_id_;
  // Indices, not pointers: a copied map must not point into the one it was copied from.
  std::unordered_map<sgraph::Id, std::vector<std::size_t>> doors_of_room_;
  SegmentTree walls_;
};

}  // namespace snav::map
