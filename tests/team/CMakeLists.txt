# The team's allocation: exact against exhaustive enumeration (on seeded costs and on the
# planner's), fast against exact (label unit).
uavsim_test(team_test unit allocation_test.cpp arrival_test.cpp deconflict_test.cpp holding_test.cpp lateral_test.cpp
            separation_test.cpp
            team_costs_test.cpp)
target_link_libraries(team_test PRIVATE uavsim_team uavsim_scenario)
# A thousand random team missions: safe, within limits, deterministic (label unit).
uavsim_test(random_team_test unit random_team_test.cpp)
target_link_libraries(random_team_test PRIVATE uavsim_team)
# The team's world on the shipped team scenarios (label sim).
uavsim_test(team_world_test sim team_world_test.cpp)
target_link_libraries(team_world_test PRIVATE uavsim_team)
