uavsim_test(planner_test unit
  apf_test.cpp
  dijkstra_test.cpp
  edge_cost_test.cpp
  planner_test.cpp
  threat_index_test.cpp
  voronoi_test.cpp
)
target_link_libraries(planner_test PRIVATE uavsim_planner uavsim_sim)
