# The interactive viewer: a live sim::World drawn by render::FigureRenderer (OSMesa) and shown
# in a plain X11 window (an XImage blit; no GLX, no libGL: one GL implementation per process),
# with a Dear ImGui control panel drawn by the same offscreen renderer.
find_package(X11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(VIEWER_IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(uavsim_viewer STATIC
  control_panel.cpp
  viewer.cpp
  viewer_app.cpp
  input_queue.cpp
  x11_window.cpp
)
target_include_directories(uavsim_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_viewer
  PUBLIC uavsim_figure uavsim_render
  PRIVATE X11::X11 PkgConfig::VIEWER_IMGUI uavsim_options)
