# What goes in and out: the error family (InputError, OutputError), output files that appear
# whole or not at all, whole input files, the run folder (its files and its lock), and the JSON
# reader with the path of every value and "did you mean" (io/json).
add_library(uavsim_io STATIC atomic_file.cpp errors.cpp read_file.cpp run_folder.cpp
                             json/json_reader.cpp)
target_include_directories(uavsim_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_io PUBLIC nlohmann_json::nlohmann_json PRIVATE uavsim_options)
