add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE uavsim_planner uavsim_sim benchmark::benchmark uavsim_options)
target_compile_definitions(bench_planner PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_planner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE uavsim_render benchmark::benchmark uavsim_options)

# The comparison with grid A* and OMPL's sampling planners (docs/comparison.md); the baselines
# themselves are planning methods in src/planner (grid_search, ompl_search).
add_executable(bench_compare bench_compare.cpp compare/evaluate.cpp)
target_include_directories(bench_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_compare PRIVATE uavsim_planner uavsim_sim benchmark::benchmark uavsim_options)
target_compile_definitions(bench_compare PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Scale: 10 to 100,000 radars (docs/performance.md, "Scale").
add_executable(bench_scale bench_scale.cpp delaunay_floor.cpp)
target_link_libraries(bench_scale PRIVATE uavsim_figure uavsim_render uavsim_sim uavsim_planner benchmark::benchmark uavsim_options CGAL::CGAL)
# scale_fixture.h: the density goldens' missions, whose frames are timed here.
target_include_directories(bench_scale PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/figure)
# A scale field as a scenario file, for timing a whole run (scripts/bench-scale.sh).
add_executable(scale_scenario scale_scenario.cpp)
target_link_libraries(scale_scenario PRIVATE uavsim_planner nlohmann_json::nlohmann_json uavsim_options)
target_include_directories(scale_scenario PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Soak: the paper mission 1,000 times in one process, memory flat (docs/performance.md, "Soak").
add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE uavsim_figure uavsim_render uavsim_sim uavsim_planner uavsim_options)
target_compile_definitions(soak PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Campaign throughput: paper-sized missions per minute on 1 and 2 workers (docs/performance.md).
add_executable(bench_campaign bench_campaign.cpp)
target_link_libraries(bench_campaign PRIVATE uavsim_campaign benchmark::benchmark uavsim_options)
target_compile_definitions(bench_campaign PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The team's allocation: exact against fast, time against size, the leg costs (docs/teams.md).
add_executable(bench_team bench_team.cpp)
target_link_libraries(bench_team PRIVATE uavsim_team uavsim_scenario uavsim_planner benchmark::benchmark uavsim_options)
target_compile_definitions(bench_team PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_team PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # team/seeded_costs.h
