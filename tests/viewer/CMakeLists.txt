# The interactive viewer. Label: viewer. viewer_test needs no display (state machine, panel
# and renderer hook on OSMesa); viewer_x11_test starts its own Xvfb (Debian package xvfb) on a
# free display for each test process and runs the real window and `uavsim view`.
uavsim_test(viewer_test viewer viewer_test.cpp ui_hook_test.cpp input_queue_test.cpp
            team_viewer_test.cpp)
target_link_libraries(viewer_test PRIVATE uavsim_viewer)
find_package(PkgConfig REQUIRED)
pkg_check_modules(VIEWER_TEST_IMGUI REQUIRED IMPORTED_TARGET imgui)
target_link_libraries(viewer_test PRIVATE PkgConfig::VIEWER_TEST_IMGUI)

uavsim_test(viewer_x11_test viewer viewer_x11_test.cpp xvfb.cpp)
target_link_libraries(viewer_x11_test PRIVATE uavsim_viewer)
target_compile_definitions(viewer_x11_test PRIVATE UAVSIM_EXE="$<TARGET_FILE:uavsim>"
                           UAVSIM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(viewer_x11_test uavsim)
find_package(X11 REQUIRED)  # the tests act as a second X client (window manager, resizes)
target_link_libraries(viewer_x11_test PRIVATE X11::X11)
