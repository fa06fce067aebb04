# The comparison's yardsticks and baselines (bench/compare, src/planner/grid_search, ompl_search).
uavsim_test(compare_test unit compare_test.cpp ${PROJECT_SOURCE_DIR}/bench/compare/evaluate.cpp)
target_include_directories(compare_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(compare_test PRIVATE uavsim_planner uavsim_sim)
target_compile_definitions(compare_test PRIVATE UAVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
