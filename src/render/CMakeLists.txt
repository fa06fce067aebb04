# uavsim_render: Scene -> pixels offscreen (OSMesa, OpenGL 3.3 core), text with Dear ImGui,
# PNG via stb, video via an ffmpeg child. Depends on Eigen only (no sim, no planner).
add_library(uavsim_render STATIC
  async_png_writer.cpp
  image_compare.cpp
  png_reader.cpp
  png_writer.cpp
  video_writer.cpp
)
target_include_directories(uavsim_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_render
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE uavsim_options)
