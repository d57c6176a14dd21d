# Building sources other than S-Graphs (BIM walls, iS-Graphs CSV, occupancy maps) in, and
# other stacks' formats out.
add_library(snav_building
  import_result.cc
  import_svg.cc
  bim_walls.cc
  wall_pairing.cc
  door_room_ids.cc
  plan_solid.cc
  wall_plan_import.cc
  sgraphs_echo_export.cc
  wall_openings.cc
  occupancy_map.cc
  room_segmentation.cc
  occupancy_import.cc
  segmentation_score.cc
  polygon_raster.cc
  grid_components.cc
  cell_outline.cc
  image_file.cc
  building_import.cc
  building_export.cc
)
snav_library_includes(snav_building)
target_link_libraries(snav_building
  PUBLIC snav_map nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::STB ${SNAV_WARNINGS})
target_compile_options(snav_building PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
