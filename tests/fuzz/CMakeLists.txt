# libFuzzer targets (SNAV_FUZZ=ON, clang). Run them with tests/fuzz/run_fuzzers.sh.
function(snav_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} snav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE SNAV_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes"
                                             SNAV_FUZZ_SUITE_DIR="${PROJECT_SOURCE_DIR}/scenes/suites")
endfunction()

snav_add_fuzzer(scene_loader_fuzzer scene_loader_fuzzer.cc snav_map)
snav_add_fuzzer(graph_dump_fuzzer graph_dump_fuzzer.cc snav_sgraph)
snav_add_fuzzer(urdf_importer_fuzzer urdf_importer_fuzzer.cc snav_sim)
snav_add_fuzzer(suite_parser_fuzzer suite_parser_fuzzer.cc snav_eval)
snav_add_fuzzer(results_reader_fuzzer results_reader_fuzzer.cc snav_eval)

# CI's short run: a few seconds per target from the seed corpus, plus the committed
# reproducers; a fixed seed and input count, so CI passes or fails the same way every time
# (the random-seeded long runs, docs/testing.md, look for new findings).
add_test(NAME fuzz.short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh ${PROJECT_BINARY_DIR}
         --seconds 60 --runs 2000 --seed 1)
set_tests_properties(fuzz.short PROPERTIES LABELS "fuzz" TIMEOUT 600)
# The runner itself, on a stand-in target that crashes: a failure keeps its log and inputs.
add_test(NAME fuzz.runner COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers_test.sh)
set_tests_properties(fuzz.runner PROPERTIES LABELS "fuzz" TIMEOUT 120)
