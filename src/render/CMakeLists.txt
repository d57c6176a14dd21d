# The render library: EGL off-screen OpenGL and MuJoCo's renderer. Only this library links
# GL; the core never does.
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(PNG REQUIRED)
add_library(snav_render egl_context.cc video_writer.cc frame_encoder.cc overlay_raster.cc run_renderer.cc)
snav_library_includes(snav_render)
target_link_libraries(snav_render PUBLIC snav_sim snav_os OpenGL::EGL OpenGL::OpenGL PRIVATE PNG::PNG ${CMAKE_DL_LIBS} ${SNAV_WARNINGS})
