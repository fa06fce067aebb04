# uavsim_render: Scene -> pixels offscreen (OSMesa, OpenGL 3.3 core), text with Dear ImGui,
# PNG via stb, video via an ffmpeg child. Depends on Eigen only (no sim, no planner).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # also brings -lstb (stb_truetype)
find_package(ZLIB REQUIRED)  # deflate for the PNG encoder (png_writer.cpp)

# Dear ImGui's OpenGL3 renderer backend, compiled from Debian's libimgui-dev sources. ImGui 1.86
# skips its own GLX-based loader when IMGUI_IMPL_OPENGL_LOADER_CUSTOM is defined and then
# expects the GL declarations to be present already; OSMesa exports the entry points.
set(UAVSIM_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Dear ImGui backend sources (Debian libimgui-dev)")
if(NOT EXISTS ${UAVSIM_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
  message(FATAL_ERROR "imgui_impl_opengl3.cpp not found in ${UAVSIM_IMGUI_BACKENDS}; "
                      "install Debian package libimgui-dev (scripts/install-deps.sh)")
endif()
add_library(uavsim_imgui_opengl3 OBJECT ${UAVSIM_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_compile_definitions(uavsim_imgui_opengl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM
                           GL_GLEXT_PROTOTYPES)
# SHELL: keeps each "-include file" pair together (CMake de-duplicates bare options).
target_compile_options(uavsim_imgui_opengl3 PRIVATE "SHELL:-include GL/gl.h"
                       "SHELL:-include GL/glext.h")
target_include_directories(uavsim_imgui_opengl3 PRIVATE /usr/include/imgui/backends)
target_link_libraries(uavsim_imgui_opengl3 PRIVATE PkgConfig::IMGUI)
set_target_properties(uavsim_imgui_opengl3 PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(uavsim_render STATIC
  async_png_writer.cpp
  circle_pass.cpp
  color_bar.cpp
  colormap.cpp
  coverage_pass.cpp
  coverage_raster.cpp
  figure_renderer.cpp
  gl_context.cpp
  gl_program.cpp
  heat_pass.cpp
  image_compare.cpp
  imgui_layer.cpp
  label_placement.cpp
  legend_layout.cpp
  line_pass.cpp
  marker_pass.cpp
  overlay.cpp
  plot_layout.cpp
  png_reader.cpp
  png_writer.cpp
  scene_geometry.cpp
  synthetic_scene.cpp
  video_writer.cpp
  $<TARGET_OBJECTS:uavsim_imgui_opengl3>
)
target_include_directories(uavsim_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(uavsim_render PRIVATE /usr/include/imgui/backends)
target_link_libraries(uavsim_render
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE uavsim_io PkgConfig::IMGUI PkgConfig::OSMESA ZLIB::ZLIB uavsim_options)
