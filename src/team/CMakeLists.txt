# The team: which UAV attacks which targets in which order (docs/teams.md). allocation.cpp has
# no dependencies (leg costs in, routes out); team_costs.cpp gets the leg costs from the planner.
add_library(uavsim_team STATIC allocation.cpp arrival.cpp deconflict.cpp holding.cpp separation.cpp
                            team_costs.cpp)
target_include_directories(uavsim_team PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_team PUBLIC uavsim_planner PRIVATE uavsim_options)
