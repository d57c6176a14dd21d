find_package(benchmark REQUIRED)
# Benchmarks measure internals too (the mesh search, the space set-up), as the tests do.
include_directories(${PROJECT_SOURCE_DIR}/src)
add_executable(snav_bench_map map_benchmark.cc)
target_link_libraries(snav_bench_map PRIVATE snav_map benchmark::benchmark snav_warnings)
target_compile_definitions(snav_bench_map PRIVATE SNAV_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(snav_bench_planner planner_benchmark.cc)
target_link_libraries(snav_bench_planner PRIVATE snav_planner benchmark::benchmark snav_warnings)
target_compile_definitions(snav_bench_planner PRIVATE SNAV_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(snav_bench_sim sim_benchmark.cc)
target_link_libraries(snav_bench_sim PRIVATE snav_nav snav_sim snav_planner benchmark::benchmark snav_warnings)
target_compile_definitions(snav_bench_sim PRIVATE SNAV_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TARGET snav_render)
  add_executable(snav_bench_render render_benchmark.cc)
  target_link_libraries(snav_bench_render PRIVATE snav_render benchmark::benchmark snav_warnings)
  target_compile_definitions(snav_bench_render PRIVATE SNAV_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

add_executable(snav_bench_growth growth_benchmark.cc)
target_link_libraries(snav_bench_growth PRIVATE snav_eval snav_sim snav_planner snav_warnings)
target_compile_definitions(snav_bench_growth PRIVATE SNAV_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One input read, for /usr/bin/time -v (benchmarks/load_cost.sh).
add_executable(snav_bench_input_cost input_cost.cc)
target_link_libraries(snav_bench_input_cost PRIVATE snav_sgraph snav_planner snav_warnings)

add_executable(snav_bench_results results_benchmark.cc)
target_link_libraries(snav_bench_results PRIVATE snav_eval benchmark::benchmark snav_warnings)
