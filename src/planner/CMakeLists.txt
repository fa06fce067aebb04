# The planning library: geometry in, plan out. CGAL is confined to voronoi_roadmap.cpp.
add_library(uavsim_planner STATIC
  apf.cpp
  dijkstra.cpp
  edge_cost.cpp
  plan.cpp
  planner.cpp
  threat_field.cpp
  threat_index.cpp
  threat_region.cpp
  voronoi_roadmap.cpp
)
target_include_directories(uavsim_planner PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_planner PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL uavsim_options)
