add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE uavsim_planner uavsim_sim benchmark::benchmark uavsim_options)
target_compile_definitions(bench_planner PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
