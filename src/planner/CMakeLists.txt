# The planning library: geometry in, plan out. CGAL is confined to voronoi_roadmap.cpp,
# voronoi_updater.cpp and power_diagram.cpp, OMPL to ompl_search.cpp, FFTW to split_sum.cpp.
add_library(uavsim_planner STATIC
  apf.cpp
  baseline_methods.cpp
  corridor_graph.cpp
  corridor_routes.cpp
  detour.cpp
  dijkstra.cpp
  edge_cost.cpp
  fine_cost.cpp
  grid_search.cpp
  homotopy.cpp
  lead_in.cpp
  method.cpp
  ompl_search.cpp
  paper_method.cpp
  path_optimizer.cpp
  plan.cpp
  planner.cpp
  planner_update.cpp
  power_diagram.cpp
  refined_method.cpp
  roadmap_border.cpp
  split_sum.cpp
  threat_density.cpp
  threat_field.cpp
  threat_index.cpp
  threat_region.cpp
  threat_sums.cpp
  voronoi_roadmap.cpp
  voronoi_updater.cpp
)
target_include_directories(uavsim_planner PUBLIC ${PROJECT_SOURCE_DIR}/src)
# FFTW's threads library (Debian's libfftw3-dev ships it; its .pc file does not name it).
find_library(FFTW3_THREADS_LIBRARY fftw3_threads REQUIRED)
target_link_libraries(uavsim_planner PUBLIC Eigen3::Eigen Threads::Threads PRIVATE CGAL::CGAL ${FFTW3_THREADS_LIBRARY} PkgConfig::FFTW3
                      uavsim_options)
# Debian's omplConfig.cmake provides variables, no target, and also lists
# libboost_filesystem.so, which libompl-dev does not pull in; libompl.so carries its own
# dependencies, so it is linked alone.
set(uavsim_ompl_libs ${OMPL_LIBRARIES})
list(FILTER uavsim_ompl_libs INCLUDE REGEX "libompl")
target_include_directories(uavsim_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(uavsim_planner PRIVATE ${uavsim_ompl_libs})
