add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE uavsim_planner uavsim_sim benchmark::benchmark uavsim_options)
target_compile_definitions(bench_planner PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE uavsim_render benchmark::benchmark uavsim_options)

# The comparison with grid A* and OMPL's sampling planners (docs/comparison.md); needs OMPL.
find_package(ompl QUIET)
if(OMPL_FOUND)
  # Debian's omplConfig.cmake also lists libboost_filesystem.so, whose libboost-filesystem-dev
  # libompl-dev does not pull in; libompl.so itself carries its dependencies, so link it alone.
  set(uavsim_ompl_libs ${OMPL_LIBRARIES})
  list(FILTER uavsim_ompl_libs INCLUDE REGEX "libompl")
  add_executable(bench_compare bench_compare.cpp compare/evaluate.cpp compare/grid_planner.cpp
                 compare/ompl_planner.cpp)
  target_include_directories(bench_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(bench_compare SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(bench_compare PRIVATE uavsim_planner uavsim_sim benchmark::benchmark uavsim_options
                        ${uavsim_ompl_libs})
  target_compile_definitions(bench_compare PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "OMPL not found (apt-get install libompl-dev): bench_compare is not built")
endif()
