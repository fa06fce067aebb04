# The Python module under pytest (Debian's python3-pytest), against the command line (label
# python): plans, summaries and pixels equal, argument checks, threads, Ctrl-C, the GIL, the
# stub, and docs/python.md's example.
if(UAVSIM_PYTHON)
  set(python_test_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "UAVSIM_EXE=$<TARGET_FILE:uavsim>"
                      "MPLBACKEND=Agg")
  set(python_test_timeout 600)
  if(UAVSIM_SANITIZE)
    # Debian's python3 is not instrumented, the module is: the sanitizers' runtimes must be the
    # first libraries loaded (LD_PRELOAD). No leak check: the interpreter keeps objects alive
    # to its end by design. The options the executables compile in (sanitizer_defaults.cpp)
    # are given here, for python3.
    set(preload "")
    foreach(sanitizer address undefined)
      string(FIND "${UAVSIM_SANITIZE}" ${sanitizer} found)
      if(found GREATER -1)
        set(runtime libasan.so)
        if(sanitizer STREQUAL undefined)
          set(runtime libubsan.so)
        endif()
        execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime}
                        OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
        list(APPEND preload ${path})
      endif()
    endforeach()
    string(REPLACE ";" ":" preload "${preload}")
    list(APPEND python_test_env "LD_PRELOAD=${preload}"
         "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:detect_stack_use_after_return=1"
         "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
    set(python_test_timeout 3600)
  endif()
  add_test(NAME Python.Pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.Pytest PROPERTIES LABELS python TIMEOUT ${python_test_timeout}
                       ENVIRONMENT "${python_test_env}")
  # The threads' test a hundred times over in one process: a race that corrupts one run in
  # three cannot pass, and in the sanitized build any report fails it.
  add_test(NAME Python.ThreadsHundredRounds
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python/test_threads.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.ThreadsHundredRounds PROPERTIES LABELS python
                       TIMEOUT ${python_test_timeout}
                       ENVIRONMENT "${python_test_env};UAVSIM_THREAD_ROUNDS=100")
endif()
