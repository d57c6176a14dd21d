# `cmake --install`: the libraries, their public headers (with the generated build_info.h),
# the snav binary, the bundled robots and scenes, and a package for consumers: exported
# targets snav::<module> (snavConfig.cmake) and snav.pc for pkg-config.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(snav_installed_libraries snav_os snav_sgraph snav_map snav_semantic snav_geometric
    snav_planner snav_sim snav_nav snav_eval snav_building snav_harness)
if(TARGET snav_render)
  list(APPEND snav_installed_libraries snav_render)
endif()
# Consumers write snav::planner; inside this build the targets keep their snav_ names.
foreach(lib IN LISTS snav_installed_libraries)
  string(REGEX REPLACE "^snav_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
endforeach()

install(TARGETS ${snav_installed_libraries} EXPORT snavTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS snav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(snav_header_excludes)
if(NOT TARGET snav_render)
  # Without the render library its headers (and the overlays that need them) would dangle.
  set(snav_header_excludes PATTERN "render" EXCLUDE PATTERN "plan_overlays.h" EXCLUDE)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/snav ${PROJECT_BINARY_DIR}/include/snav
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${snav_header_excludes})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenes
  DESTINATION ${CMAKE_INSTALL_DATADIR}/snav)

set(snav_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/snav)
install(EXPORT snavTargets NAMESPACE snav:: DESTINATION ${snav_cmake_dir})
set(SNAV_WITH_RENDER_LIBRARY OFF)
if(TARGET snav_render)
  set(SNAV_WITH_RENDER_LIBRARY ON)
endif()
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/snavConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/snavConfig.cmake INSTALL_DESTINATION ${snav_cmake_dir}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/snavConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/snavConfig.cmake
              ${PROJECT_BINARY_DIR}/package/snavConfigVersion.cmake
  DESTINATION ${snav_cmake_dir})

# snav.pc: static archives, so Libs names every library in link order and every library they
# need; the prefix is found from the file's own place, so an install under --prefix works.
file(RELATIVE_PATH SNAV_PC_PREFIX_FROM_PCDIR /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
string(REGEX REPLACE "/$" "" SNAV_PC_PREFIX_FROM_PCDIR "${SNAV_PC_PREFIX_FROM_PCDIR}")
set(SNAV_PC_LIBS "")
foreach(lib snav_harness snav_building snav_eval snav_nav snav_render snav_planner snav_semantic
            snav_sim snav_geometric snav_map snav_sgraph snav_os)
  if(TARGET ${lib})
    string(APPEND SNAV_PC_LIBS " -l${lib}")
  endif()
endforeach()
set(SNAV_PC_REQUIRES "yaml-cpp nlohmann_json eigen3 urdfdom tinyxml2 stb")
# OMPL's own .pc asks for -std=c++14, so its flags are written here instead of required.
set(SNAV_PC_CFLAGS "-DBOOST_GEOMETRY_NO_ROBUSTNESS")
foreach(dir IN LISTS OMPL_INCLUDE_DIRS)
  if(NOT dir STREQUAL "/usr/include" AND NOT dir MATCHES "eigen3$")
    string(APPEND SNAV_PC_CFLAGS " -I${dir}")
  endif()
endforeach()
set(SNAV_PC_DEP_LIBS "-lompl -lmujoco -lgmpxx -lmpfr -lgmp -pthread")
if(TARGET snav_render)
  string(APPEND SNAV_PC_REQUIRES " egl opengl libpng")
  foreach(lib IN LISTS CMAKE_DL_LIBS)
    string(APPEND SNAV_PC_DEP_LIBS " -l${lib}")
  endforeach()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/snav.pc.in ${PROJECT_BINARY_DIR}/package/snav.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/snav.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
