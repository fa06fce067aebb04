# The scenario: its model (what a run needs) and its reader and validator
# (docs/scenario-format.md). Knows the planner's types, not the world.
add_library(uavsim_scenario STATIC scenario.cpp)
target_include_directories(uavsim_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_scenario PUBLIC uavsim_io uavsim_planner PRIVATE uavsim_options)
