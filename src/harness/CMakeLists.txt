# What a case is and how it runs: plan, drive, measure, report; campaigns of cases (parallel,
# resumed, sharded, merged, on Slurm). Links the render library when it is built, for media.
add_library(snav_harness
  case_runner.cc
  run_report.cc
  plan_report.cc
  map_summary.cc
  jobs.cc
  campaign_runner.cc
  campaign_report.cc
  campaign_merge.cc
  stress_campaign.cc
  slurm_campaign.cc
)
snav_library_includes(snav_harness)
target_link_libraries(snav_harness PUBLIC snav_eval snav_nav snav_sim nlohmann_json::nlohmann_json
                      PRIVATE ${SNAV_WARNINGS})
if(TARGET snav_render)
  target_sources(snav_harness PRIVATE plan_overlays.cc)
  target_link_libraries(snav_harness PUBLIC snav_render)
  # Media (summary images, videos) of a case; without the render library only plan.svg.
  target_compile_definitions(snav_harness PRIVATE SNAV_WITH_RENDER=1)
endif()
