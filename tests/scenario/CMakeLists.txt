# The scenario: loading and validation, every problem named (label unit).
uavsim_test(scenario_test unit scenario_test.cpp team_scenario_test.cpp)
target_link_libraries(scenario_test PRIVATE uavsim_scenario)

# Mutated scenario files load or fail with named problems, never crash (label unit).
uavsim_test(scenario_fuzz_test unit scenario_fuzz_test.cpp)
target_link_libraries(scenario_fuzz_test PRIVATE uavsim_sim)  # a file that loads is flown a few steps
