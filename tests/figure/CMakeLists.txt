# Mission figures: World -> Scene -> pixels. Labels: render (behaviour), golden (images).
uavsim_test(figure_test render figure_test.cpp)
target_link_libraries(figure_test PRIVATE uavsim_figure uavsim_golden)

uavsim_test(density_test render density_test.cpp)
target_link_libraries(density_test PRIVATE uavsim_figure)

uavsim_test(golden_figure_test golden golden_figure_test.cpp)
target_link_libraries(golden_figure_test PRIVATE uavsim_figure uavsim_golden)

uavsim_test(golden_density_test golden golden_density_test.cpp)
target_link_libraries(golden_density_test PRIVATE uavsim_figure uavsim_golden)

# Not a test: the mission figure across a seeded scale field, with its frame times.
add_executable(density_demo density_demo.cpp)
target_link_libraries(density_demo PRIVATE uavsim_figure uavsim_options)
