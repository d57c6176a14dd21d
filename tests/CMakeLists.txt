find_package(GTest REQUIRED)
include(GoogleTest)

add_library(snav_test_support STATIC test_support.cc)
target_include_directories(snav_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(snav_test_support PRIVATE SNAV_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(snav_test_support PUBLIC GTest::gtest GTest::gtest_main snav_warnings)

# snav_add_test(NAME SOURCES... LIBS ... LABELS ...): one gtest binary, tests discovered.
function(snav_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE snav_test_support ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

snav_add_test(os_tests SOURCES os/input_file_test.cc os/output_file_test.cc os/child_process_test.cc
  LIBS snav_os LABELS unit)
snav_add_test(sgraph_tests
  SOURCES sgraph/scene_loader_test.cc sgraph/graph_dump_importer_test.cc sgraph/yaml_document_test.cc
          sgraph/grid_building_test.cc
  LIBS snav_sgraph snav_map LABELS unit)
# Readers' cost against their input's size, counted in allocations: its own binary, since
# it replaces the global operator new.
snav_add_test(input_cost_tests
  SOURCES allocation_counter.cc sgraph/outline_cost_test.cc planner/path_file_cost_test.cc
  LIBS snav_sgraph snav_planner LABELS unit)
snav_add_test(map_tests
  SOURCES map/geometry_test.cc map/room_contour_test.cc map/doorway_passage_test.cc map/signed_distance_field_test.cc
          map/global_map_test.cc map/map_svg_test.cc
  LIBS snav_map LABELS unit)
snav_add_test(building_tests
  SOURCES building/import_result_test.cc
          building/bim_walls_test.cc
          building/wall_pairing_test.cc
          building/wall_plan_import_test.cc
          building/sgraphs_echo_export_test.cc
          building/occupancy_map_test.cc
          building/occupancy_score_test.cc
          building/occupancy_import_test.cc
  LIBS snav_building LABELS unit)
snav_add_test(scenes_tests SOURCES scenes/bundled_scenes_test.cc LIBS snav_map LABELS unit)
if(TARGET snav_render)
  snav_add_test(render_tests
    SOURCES render/egl_context_test.cc render/run_renderer_test.cc render/overlay_raster_test.cc
    LIBS snav_render LABELS render)
endif()

# snav_add_script_test(NAME SCRIPT LABELS): a script run on the built snav and the source root.
function(snav_add_script_test name script labels)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:snav>
                                ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction()

# End-to-end checks of the CLI's exit codes and outputs, through the real binary.
snav_add_script_test(cli.e2e cli/cli_e2e_test.sh "e2e")
snav_add_script_test(cli.regress_e2e cli/regress_e2e_test.sh "e2e")
snav_add_script_test(cli.bad_input cli/bad_input_test.sh "e2e")
snav_add_script_test(cli.determinism cli/determinism_test.sh "e2e;determinism")
# A real one-node Slurm cluster (munged, slurmctld, slurmd on loopback): skipped (77)
# without root or the packages. RUN_SERIAL: it owns ports 6817/6818 and /run/munge.
snav_add_script_test(slurm.regress slurm/slurm_regress_test.sh "slurm")
set_tests_properties(slurm.regress PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 900)
snav_add_script_test(cli.stress_e2e cli/stress_e2e_test.sh "e2e")
snav_add_script_test(cli.results_e2e cli/results_e2e_test.sh "e2e")
snav_add_script_test(cli.outputs_e2e cli/outputs_e2e_test.sh "e2e")
snav_add_script_test(cli.import_e2e cli/import_e2e_test.sh "e2e")
snav_add_script_test(cli.hostile_input cli/hostile_input_test.sh "e2e")
snav_add_script_test(cli.bench_arena cli/bench_arena_test.sh "e2e")
set_tests_properties(cli.bench_arena PROPERTIES SKIP_RETURN_CODE 77)
snav_add_script_test(sim.robot_suite cli/robot_suite_test.sh "e2e;sim;slow")
# The installed package used from outside the tree (find_package and pkg-config). Not in
# the sanitizer build: a consumer would need the sanitizer flags as well.
if(NOT SNAV_SANITIZE)
  add_test(NAME package.consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.sh
                                         ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.consumer PROPERTIES LABELS "package;e2e" TIMEOUT 300
    ENVIRONMENT "CMAKE=${CMAKE_COMMAND};CXX=${CMAKE_CXX_COMPILER}")
endif()

snav_add_test(geometric_tests
  SOURCES geometric/planning_region_test.cc geometric/geometric_planner_test.cc geometric/visibility_graph_test.cc
          geometric/region_samplers_test.cc geometric/path_tightening_test.cc
          geometric/exact_optimum_test.cc geometric/polyanya_test.cc
  LIBS snav_geometric snav_eval LABELS unit)
snav_add_test(semantic_tests SOURCES semantic/semantic_graph_test.cc semantic/room_geodesic_test.cc
  LIBS snav_semantic snav_geometric LABELS unit)
snav_add_test(snav_tests SOURCES planner/snav_planner_test.cc planner/path_file_test.cc LIBS snav_planner snav_eval LABELS unit)
snav_add_test(sim_tests
  SOURCES sim/urdf_importer_test.cc sim/regulation_functions_test.cc sim/path_progress_test.cc
          sim/rollout_test.cc
          sim/drive_limits_test.cc sim/motion_monitor_test.cc sim/turn_rate_loop_test.cc
          sim/robot_profile_test.cc sim/real_robots_test.cc sim/mujoco_error_guard_test.cc
          sim/mjcf_names_test.cc sim/mjcf_builder_test.cc
  LIBS snav_sim snav_planner LABELS sim)
snav_add_test(nav_tests
  SOURCES nav/door_detector_test.cc nav/replanning_navigator_test.cc
  LIBS snav_nav LABELS sim)
# Campaign logic called as a library: one test drives a real two-room case (hence `sim`).
snav_add_test(harness_tests SOURCES harness/campaign_test.cc harness/plug_points_test.cc
  LIBS snav_harness LABELS sim)
target_include_directories(harness_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
snav_add_test(eval_tests
  SOURCES eval/suite_test.cc eval/baseline_test.cc eval/result_store_test.cc eval/campaign_reports_test.cc eval/stress_summary_test.cc
          eval/run_metrics_test.cc
  LIBS snav_eval LABELS unit)
