# The Python module `snav` (pybind11), built into ${CMAKE_BINARY_DIR}/python: import it with
# PYTHONPATH=build/python.
# Debian's pybind11 and pytest serve the system interpreter, so it is the default one.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 REQUIRED CONFIG)

# A shared module links the static libraries, so their code must be position-independent.
foreach(lib snav_os snav_sgraph snav_map snav_semantic snav_geometric snav_planner snav_sim
            snav_nav snav_eval snav_building snav_harness snav_render)
  if(TARGET ${lib})
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

pybind11_add_module(snav_python MODULE NO_EXTRAS snav_module.cc)
set_target_properties(snav_python PROPERTIES OUTPUT_NAME snav
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(snav_python PRIVATE snav_harness snav_eval nlohmann_json::nlohmann_json
                      ${SNAV_WARNINGS})

if(SNAV_BUILD_TESTS)
  add_test(NAME python.module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                      ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.module PROPERTIES LABELS "python" TIMEOUT 300
    ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SNAV_BIN=$<TARGET_FILE:snav>;SNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
