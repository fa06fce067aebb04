# The planning library: geometry in, plan out. Its public headers are the files of this folder
# (the Planner, its Plan and Method, the ThreatField, geometry, the yardstick); the subfolders
# are its rooms, internal to it (docs/architecture.md): cost/ (edge costs, threat sums, split
# sums, density), roadmap/ (the Voronoi roadmap, its updater and border, Dijkstra), corridor/
# (the power diagram and the corridor graph), methods/ (paper, refined, baseline). Code outside
# src/planner includes none of them (the ctest Layout.PlannerRoomsAreInternal). CGAL is confined
# to roadmap/voronoi_roadmap.cpp, roadmap/voronoi_updater.cpp and corridor/power_diagram.cpp,
# OMPL to methods/baseline/ompl_search.cpp, FFTW to cost/split_sum.cpp.
# A method's folder is found, not listed: adding a method touches its own folder and one row of
# methods/registry.cpp, nothing else (docs/planner.md, "Adding a method").
file(GLOB uavsim_method_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/methods/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/methods/*/*.cpp)
add_library(uavsim_planner STATIC
  ${uavsim_method_sources}
  fine_cost.cpp
  grid_cells.cpp
  leg_costs.cpp
  method.cpp
  plan.cpp
  path_margin.cpp
  planner.cpp
  threat_field.cpp
  threat_index.cpp
  corridor/corridor_graph.cpp
  corridor/corridor_routes.cpp
  corridor/detour.cpp
  corridor/homotopy.cpp
  corridor/power_diagram.cpp
  cost/edge_cost.cpp
  cost/split_sum.cpp
  cost/threat_density.cpp
  cost/threat_sums.cpp
  roadmap/dijkstra.cpp
  roadmap/edge_buckets.cpp
  roadmap/roadmap_border.cpp
  roadmap/threat_region.cpp
  roadmap/voronoi_roadmap.cpp
  roadmap/voronoi_updater.cpp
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
