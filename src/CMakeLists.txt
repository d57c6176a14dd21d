# Core libraries, one per module; data flows one way (sgraph -> map -> ...). None links GL.

configure_file(build_info.h.in ${PROJECT_BINARY_DIR}/include/snav/build_info.h @ONLY)

# Operating-system facilities: reading input files safely, starting programs without a shell.
add_library(snav_os os/input_file.cc os/child_process.cc os/output_file.cc)
# Every library: its public headers under include/snav/<module>/, its internals under src/.
function(snav_library_includes target)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
endfunction()
snav_library_includes(snav_os)
target_link_libraries(snav_os PRIVATE ${SNAV_WARNINGS})

add_library(snav_sgraph
  sgraph/scene.cc
  sgraph/scene_error.cc
  sgraph/scene_checks.cc
  sgraph/yaml_document.cc
  sgraph/scene_loader.cc
  sgraph/graph_dump_importer.cc
  sgraph/scene_writer.cc
  sgraph/grid_building.cc
)
snav_library_includes(snav_sgraph)
target_link_libraries(snav_sgraph PUBLIC yaml-cpp snav_os PRIVATE ${SNAV_WARNINGS})

add_library(snav_map
  map/geometry.cc
  map/room_contour.cc
  map/doorway_passage.cc
  map/signed_distance_field.cc
  map/map_settings.cc
  map/global_map.cc
  map/map_svg.cc
)
snav_library_includes(snav_map)
target_link_libraries(snav_map PUBLIC snav_sgraph Boost::headers PRIVATE PkgConfig::STB ${SNAV_WARNINGS})
# Boost.Geometry 1.74 rescale_policy trips GCC 12 -Wmaybe-uninitialized (a false positive in its headers).
target_compile_options(snav_map PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
# Floating-point set operations without integer rescaling: rescaling cost micrometres of
# precision on contour corners. PUBLIC, so every TU sees the same Boost.Geometry policy.
target_compile_definitions(snav_map PUBLIC BOOST_GEOMETRY_NO_ROBUSTNESS)

add_library(snav_semantic
  semantic/semantic_graph.cc
  semantic/endpoint.cc
  semantic/room_geodesic.cc
)
snav_library_includes(snav_semantic)
target_link_libraries(snav_semantic PUBLIC snav_map PRIVATE snav_geometric ${SNAV_WARNINGS})

find_package(ompl REQUIRED)
# CGAL (header-only): the constrained Delaunay triangulation of the optimum's mesh.
find_package(CGAL REQUIRED)
add_library(snav_geometric
  geometric/planning_region.cc
  geometric/validity_checkers.cc
  geometric/region_samplers.cc
  geometric/planner_registry.cc
  geometric/space_setup.cc
  geometric/geometric_planner.cc
  geometric/path_shortener.cc
  geometric/path_tightening.cc
  geometric/opening_goal.cc
  geometric/visibility_graph.cc
  geometric/mesh_geometry.cc
  geometric/navigation_mesh.cc
  geometric/polyanya.cc
  geometric/exact_optimum.cc
)
target_include_directories(snav_geometric SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
snav_library_includes(snav_geometric)
target_link_libraries(snav_geometric PUBLIC snav_map ${OMPL_LIBRARIES} PRIVATE CGAL::CGAL ${SNAV_WARNINGS})
target_compile_options(snav_geometric PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

add_library(snav_planner
  planner/planner_settings.cc
  planner/subproblem_solver.cc
  planner/snav_planner.cc
  planner/path_file.cc
  planner/path_planner.cc
)
snav_library_includes(snav_planner)
target_link_libraries(snav_planner PUBLIC snav_semantic snav_geometric Threads::Threads PRIVATE nlohmann_json::nlohmann_json ${SNAV_WARNINGS})

add_library(snav_nav
  nav/door_detector.cc
  nav/replanning_navigator.cc
)
snav_library_includes(snav_nav)
target_link_libraries(snav_nav PUBLIC snav_planner snav_sim PRIVATE ${SNAV_WARNINGS})

add_library(snav_eval
  eval/statistics.cc
  eval/case_result.cc
  eval/planner_benchmark.cc
  eval/bench_report.cc
  eval/suite.cc
  eval/suite_check.cc
  eval/box_plot.cc
  eval/baseline.cc
  eval/result_store.cc
  eval/case_fingerprint.cc
  eval/junit_report.cc
  eval/html_report.cc
  eval/progress.cc
  eval/stress_summary.cc
  eval/run_metrics.cc
  eval/trajectory_file.cc
  eval/timeline_plot.cc
)
snav_library_includes(snav_eval)
target_link_libraries(snav_eval PUBLIC snav_planner snav_sim nlohmann_json::nlohmann_json PRIVATE ${SNAV_WARNINGS})

find_package(mujoco REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(snav_sim
  sim/urdf_importer.cc
  sim/mjcf_builder.cc
  sim/drive_limits.cc
  sim/motion_monitor.cc
  sim/turn_rate_loop.cc
  sim/robot_profile.cc
  sim/tracking_bound.cc
  sim/mujoco_error_guard.cc
  sim/mujoco_world.cc
  sim/regulation_functions.cc
  sim/path_tracker.cc
  sim/path_progress.cc
  sim/lidar.cc
  sim/rollout.cc
  sim/regulated_pure_pursuit.cc
)
target_include_directories(snav_sim SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
snav_library_includes(snav_sim)
target_link_libraries(snav_sim PUBLIC snav_geometric mujoco::mujoco ${urdfdom_LIBRARIES} PRIVATE tinyxml2::tinyxml2 Eigen3::Eigen ${SNAV_WARNINGS})
