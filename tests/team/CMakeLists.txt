# The team's allocation: exact against exhaustive enumeration, fast against exact (label unit).
uavsim_test(team_test unit allocation_test.cpp)
target_link_libraries(team_test PRIVATE uavsim_team)
