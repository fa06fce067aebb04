# Renderer tests. Labels: render (behaviour), golden (image comparisons).

# Golden-image helper other test directories can link.
add_library(uavsim_golden STATIC golden.cpp)
target_include_directories(uavsim_golden PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(uavsim_golden PRIVATE
  UAVSIM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  UAVSIM_GOLDEN_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-failures")
target_link_libraries(uavsim_golden PUBLIC uavsim_render GTest::gtest PRIVATE uavsim_options)

uavsim_test(render_test render render_test.cpp)
target_link_libraries(render_test PRIVATE uavsim_render)

uavsim_test(golden_render_test golden golden_render_test.cpp)
target_link_libraries(golden_render_test PRIVATE uavsim_golden uavsim_render)

# Not a test: writes the synthetic figure to PNGs for a human to look at.
add_executable(render_demo render_demo.cpp)
target_link_libraries(render_demo PRIVATE uavsim_render uavsim_options)

uavsim_test(dense_layers_test render dense_layers_test.cpp)
target_link_libraries(dense_layers_test PRIVATE uavsim_render)
