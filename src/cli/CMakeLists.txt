add_executable(snav
  main.cc
  output_file.cc
  scene_options.cc
  map_summary.cc
  map_command.cc
  planner_options.cc
  plan_report.cc
  plan_command.cc
  bench_command.cc
  scene_command.cc
  run_report.cc
  run_command.cc
  case_runner.cc
  campaign_report.cc
  campaign_runner.cc
  regress_command.cc
  merge_command.cc
  slurm_campaign.cc
  stress_command.cc
  demo_command.cc
  grid_command.cc
)
target_include_directories(snav PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(snav PRIVATE snav_eval snav_nav snav_sim nlohmann_json::nlohmann_json CLI11::CLI11 snav_warnings)
if(TARGET snav_render)
  target_sources(snav PRIVATE gl_info_command.cc plan_overlays.cc)
  target_link_libraries(snav PRIVATE snav_render)
  target_compile_definitions(snav PRIVATE SNAV_WITH_RENDER=1)  # run --render/--video, demo's video
endif()
