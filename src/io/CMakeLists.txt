# Output files that appear whole or not at all; no dependencies, used by sim and render.
add_library(uavsim_io STATIC atomic_file.cpp)
target_include_directories(uavsim_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_io PRIVATE uavsim_options)
