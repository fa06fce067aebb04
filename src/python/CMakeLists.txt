# The uavsim Python module: `PYTHONPATH=build/python python3 -c "import uavsim"` (docs/python.md).
# Python and pybind11 are found at the top (CMakeLists.txt), for the tests too.
# NO_EXTRAS: no LTO or stripping (slow links on two cores; the symbols help a debugger).
pybind11_add_module(uavsim_python MODULE NO_EXTRAS uavsim_module.cpp)
set_target_properties(uavsim_python PROPERTIES OUTPUT_NAME uavsim
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(uavsim_python PRIVATE uavsim_figure uavsim_sim uavsim_planner uavsim_options)
