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
  py_world.cpp
  scenario_binding.cpp
  team_views.cpp
  track_array.cpp
  world_binding.cpp
  world_guard.cpp
)
set_target_properties(uavsim_python PROPERTIES OUTPUT_NAME uavsim
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(uavsim_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
# uavsim_version: uavsim.__version__ is the project's VERSION (the top CMakeLists.txt).
target_link_libraries(uavsim_python PRIVATE uavsim_geo uavsim_figure uavsim_team uavsim_sim
                      uavsim_planner uavsim_version uavsim_options Threads::Threads)
# The type stub beside the module, for editors and type checkers.
configure_file(uavsim.pyi ${CMAKE_BINARY_DIR}/python/uavsim.pyi COPYONLY)

# Installed into the interpreter's module folder under the prefix: Debian's
# lib/python3/dist-packages (its deb_system scheme, on python3's default sys.path as
# /usr/lib/python3/dist-packages), else the interpreter's own prefix scheme. Relative to the
# prefix, so that `cmake --install --prefix DIR` moves it too.
if(NOT DEFINED CACHE{UAVSIM_PYTHON_INSTALL_DIR})
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
      "import sysconfig as s; n = 'deb_system' if 'deb_system' in s.get_scheme_names() else 'posix_prefix'; print(s.get_path('platlib', n, vars={'base': '', 'platbase': ''}).lstrip('/'))"
    OUTPUT_VARIABLE uavsim_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE uavsim_python_dir_status)
  if(NOT uavsim_python_dir_status EQUAL 0 OR uavsim_python_dir STREQUAL "")
    set(uavsim_python_dir lib/python3/dist-packages)
  endif()
  set(UAVSIM_PYTHON_INSTALL_DIR ${uavsim_python_dir} CACHE STRING
      "Where the Python module is installed, relative to the install prefix")
endif()
install(TARGETS uavsim_python LIBRARY DESTINATION ${UAVSIM_PYTHON_INSTALL_DIR})
install(FILES uavsim.pyi DESTINATION ${UAVSIM_PYTHON_INSTALL_DIR})
