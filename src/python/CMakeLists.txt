# The uavsim Python module: `PYTHONPATH=build/python python3 -c "import uavsim"` (docs/python.md).
# Python and pybind11 are found at the top (CMakeLists.txt), for the tests too.
# NO_EXTRAS: no LTO or stripping (slow links on two cores; the symbols help a debugger).
pybind11_add_module(uavsim_python MODULE NO_EXTRAS
  arguments.cpp
  frame_renderer.cpp
  geo_binding.cpp
  interruptible.cpp
  json_convert.cpp
  module.cpp
  plan_binding.cpp
  scenario_binding.cpp
  world_binding.cpp
  world_guard.cpp
)
set_target_properties(uavsim_python PROPERTIES OUTPUT_NAME uavsim
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(uavsim_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
# uavsim_version: uavsim.__version__ is the project's VERSION (the top CMakeLists.txt).
target_link_libraries(uavsim_python PRIVATE uavsim_geo uavsim_figure uavsim_sim uavsim_planner
                      uavsim_version uavsim_options Threads::Threads)
# The type stub beside the module, for editors and type checkers.
configure_file(uavsim.pyi ${CMAKE_BINARY_DIR}/python/uavsim.pyi COPYONLY)

