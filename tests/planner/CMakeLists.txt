uavsim_test(planner_test unit
  apf_test.cpp
  baseline_methods_test.cpp
  completeness_test.cpp
  corridor_graph_test.cpp
  dijkstra_test.cpp
  edge_cost_test.cpp
  edge_costing_test.cpp
  kernel_table_test.cpp
  leg_costs_test.cpp
  method_registry_test.cpp
  geometry_helpers_test.cpp
  paper_reference_test.cpp
  planner_test.cpp
  planner_update_test.cpp
  power_diagram_test.cpp
  refined_method_test.cpp
  threat_density_test.cpp
  threat_index_test.cpp
  threat_sums_test.cpp
  voronoi_test.cpp
)
target_link_libraries(planner_test PRIVATE uavsim_planner uavsim_sim nlohmann_json::nlohmann_json)
