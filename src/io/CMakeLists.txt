# Output files that appear whole or not at all, whole input files, the run folder (its files
# and its lock); no dependencies.
add_library(uavsim_io STATIC atomic_file.cpp read_file.cpp run_folder.cpp)
target_include_directories(uavsim_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_io PRIVATE uavsim_options)
