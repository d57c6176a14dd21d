# A project outside the tree that uses the installed snav package, as a consumer would.
cmake_minimum_required(VERSION 3.22)
project(snav_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(snav REQUIRED)
add_executable(snav_consumer main.cc)
target_link_libraries(snav_consumer PRIVATE snav::harness snav::planner)
