# Examples of the plug points: a planner and a controller of one's own in the harness's loop.
add_executable(snav_plug_points_example plug_points.cc)
target_link_libraries(snav_plug_points_example PRIVATE snav_harness snav_warnings)
if(SNAV_BUILD_TESTS)
  add_test(NAME examples.plug_points
           COMMAND snav_plug_points_example ${PROJECT_SOURCE_DIR})
  set_tests_properties(examples.plug_points PROPERTIES LABELS "e2e")
endif()
