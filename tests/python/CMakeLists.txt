# The Python module under pytest (Debian's python3-pytest), against the command line (label
# python): plans, summaries and pixels equal, errors, the GIL, and docs/python.md's example.
if(UAVSIM_PYTHON)
  add_test(NAME Python.Pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.Pytest PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;UAVSIM_EXE=$<TARGET_FILE:uavsim>;MPLBACKEND=Agg")
endif()
