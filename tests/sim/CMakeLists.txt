# Simulation tests (the scenario's own are in tests/scenario).
# The time-stepped world: replanning, hits, safety, determinism (label sim).
uavsim_test(world_test sim world_test.cpp)
target_link_libraries(world_test PRIVATE uavsim_sim)

# Random missions: every run ends, safely, deterministically (label sim).
uavsim_test(random_world_test sim random_world_test.cpp)
target_link_libraries(random_world_test PRIVATE uavsim_sim)

# Outputs written piece by piece: the JSON stream, the atomic file writer, plans.json byte for
# byte, the ceiling on events (label unit).
uavsim_test(streamed_output_test unit streamed_output_test.cpp)
target_link_libraries(streamed_output_test PRIVATE uavsim_sim)

# Geometry answers at the edges: zero kill radius, the coordinate limit, grid cells of an unused
# method, a turn limit too low for the target, a step longer than the run (label sim).
uavsim_test(geometry_answers_test sim geometry_answers_test.cpp)
target_link_libraries(geometry_answers_test PRIVATE uavsim_sim)
