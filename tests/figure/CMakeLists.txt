# Mission figures: World -> Scene -> pixels. Labels: render (behaviour), golden (images).
uavsim_test(figure_test render figure_test.cpp)
target_link_libraries(figure_test PRIVATE uavsim_figure uavsim_golden)

uavsim_test(golden_figure_test golden golden_figure_test.cpp)
target_link_libraries(golden_figure_test PRIVATE uavsim_figure uavsim_golden)
