# The team: which UAV attacks which targets in which order, and the team's world (docs/teams.md).
# allocation.cpp has no dependencies (leg costs in, routes out); team_costs.cpp gets the leg
# costs from the planner; team_world.cpp flies the team with the simulation's flight.
add_library(uavsim_team STATIC allocation.cpp arrival.cpp deconflict.cpp holding.cpp separation.cpp
                            lateral.cpp slot_allocation.cpp team_costs.cpp team_report.cpp team_world.cpp)
target_include_directories(uavsim_team PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_team PUBLIC uavsim_planner uavsim_sim PRIVATE uavsim_options)
