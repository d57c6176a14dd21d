add_executable(snav
  main.cc
  scene_options.cc
  map_command.cc
  planner_options.cc
  plan_command.cc
  bench_command.cc
  scene_command.cc
  run_command.cc
  regress_command.cc
  merge_command.cc
  slurm_options.cc
  stress_command.cc
  demo_command.cc
  grid_command.cc
  import_command.cc
  export_command.cc
  json_output.cc
  setting_flags.cc
)
target_include_directories(snav PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(snav PRIVATE snav_building snav_harness snav_eval snav_nav snav_sim nlohmann_json::nlohmann_json CLI11::CLI11 snav_warnings)
if(TARGET snav_render)
  target_sources(snav PRIVATE gl_info_command.cc)
  target_link_libraries(snav PRIVATE snav_render)
  target_compile_definitions(snav PRIVATE SNAV_WITH_RENDER=1)  # run --render/--video, demo's video
endif()
