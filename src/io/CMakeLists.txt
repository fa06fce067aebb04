# Output files that appear whole or not at all, and whole input files; no dependencies.
add_library(uavsim_io STATIC atomic_file.cpp read_file.cpp)
target_include_directories(uavsim_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_io PRIVATE uavsim_options)
