cmake_minimum_required(VERSION 3.22)
project(snav_harness VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SNAV_BUILD_RENDER "Build the EGL render library" ON)
option(SNAV_BUILD_TESTS "Build the tests" ON)
option(SNAV_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(SNAV_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SNAV_FUZZ "Build the libFuzzer targets (clang only)" OFF)

# Sanitizers apply to every target of ours, so a sanitizer build runs the whole test suite
# instrumented. UBSan findings abort (no recovery): a report is a failure, never a log line.
if(SNAV_SANITIZE)
  # -O1 and line tables: what ASan recommends, and it builds in half the time of -O2 -g.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SNAV_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for libFuzzer in every library a fuzz target reaches.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings on everywhere, for our own targets only.
add_library(snav_warnings INTERFACE)
target_compile_options(snav_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

enable_testing()

add_subdirectory(src)
add_subdirectory(src/building)
if(SNAV_BUILD_RENDER)
  add_subdirectory(src/render)
endif()
add_subdirectory(src/harness)
add_subdirectory(src/cli)
if(SNAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SNAV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SNAV_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
