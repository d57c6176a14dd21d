# The render library: EGL off-screen OpenGL. Only this library links GL; the core never does.
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
add_library(snav_render egl_context.cc)
target_include_directories(snav_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(snav_render PUBLIC OpenGL::EGL OpenGL::OpenGL PRIVATE snav_warnings)
