cmake_minimum_required(VERSION 3.25)
project(uavsim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: CGAL and Eigen are unusably slow in Debug, and the golden images and
# benchmarks are defined on the optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The program lands at build/uavsim, as the README promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(UAVSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
# A sanitized build for the tests (scripts/test-sanitized.sh builds build-asan with
# "address,undefined"): every object, ours and the tests', is instrumented, and the first report
# aborts the test (-fno-sanitize-recover), so a finding fails CI instead of scrolling past.
set(UAVSIM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
if(UAVSIM_SANITIZE)
  # GCC's "undefined" leaves out float-to-integer conversions (clang's includes them): added,
  # so that the g++ sanitized replay of the fuzz regressions catches what the fuzzer caught.
  set(uavsim_sanitizers "${UAVSIM_SANITIZE}")
  if(uavsim_sanitizers MATCHES "undefined" AND NOT uavsim_sanitizers MATCHES "float-cast-overflow")
    string(APPEND uavsim_sanitizers ",float-cast-overflow")
  endif()
  add_compile_options(-fsanitize=${uavsim_sanitizers} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${uavsim_sanitizers})
endif()
# The sanitizers' options and suppressions, compiled into an executable of a sanitized build.
function(uavsim_sanitizer_defaults target)
  if(UAVSIM_SANITIZE)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp)
  endif()
endfunction()
# libFuzzer targets (tests/fuzz, scripts/fuzz.sh): clang only. Everything is built with the
# fuzzer's coverage instrumentation; only the fuzz_* binaries link libFuzzer's main.
option(UAVSIM_FUZZ "Build the libFuzzer targets (clang, with UAVSIM_SANITIZE)" OFF)
if(UAVSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UAVSIM_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14, as scripts/fuzz.sh does")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  # One thread everywhere (planner/parallel_for.h): the code a fuzz input covers must not depend
  # on the machine's cores, so that seed 1 fuzzes the same inputs on every machine.
  add_compile_definitions(UAVSIM_SINGLE_THREADED)
endif()
option(UAVSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The Python module (src/python, docs/python.md): build/python/uavsim*.so. In a sanitized build
# it is instrumented too and its tests run Debian's (uninstrumented) python3 with the
# sanitizers' runtimes preloaded (tests/python/CMakeLists.txt). Not in the fuzzing build
# (libFuzzer's instrumentation needs its main). Its static libraries must be
# position-independent to link into a shared module; -fno-semantic-interposition keeps the
# inlining of a non-PIC build (the results are the same bits either way: no FMA, no fast-math).
if(UAVSIM_FUZZ)
  set(uavsim_python_default OFF)
else()
  set(uavsim_python_default ON)
endif()
option(UAVSIM_PYTHON "Build the uavsim Python module (pybind11)" ${uavsim_python_default})
if(UAVSIM_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
  # Debian's /usr/bin/python3 (the one with python3-numpy, -pytest and -matplotlib), not
  # whatever python3 comes first on PATH (a pyenv, a venv).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
endif()

# Warnings for our code only; determinism: no FMA contraction, no fast-math, so the same
# scenario gives the same bits on every machine of this kind.
add_library(uavsim_options INTERFACE)
target_compile_options(uavsim_options INTERFACE -Wall -Wextra -ffp-contract=off -fno-fast-math)
# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2
# (GCC bug 105329); it says nothing about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(uavsim_options INTERFACE -Wno-restrict)
endif()
# Warnings as errors: what CI's builds use (scripts/test.sh, test-sanitized.sh, fuzz.sh), so a
# warning fails CI rather than piling up. Off by default: a newer compiler's new warnings should
# not stop a user's build.
option(UAVSIM_WERROR "Treat warnings in uavsim's own code as errors" OFF)
if(UAVSIM_WERROR)
  target_compile_options(uavsim_options INTERFACE -Werror)
  # Under the sanitizers GCC 12's -Wmaybe-uninitialized fires inside libstdc++ (std::function
  # in <regex>, std::optional moves): the instrumentation hides the initialisation from the
  # flow analysis (GCC documents that sanitizers may add false positives to it). The ordinary
  # build keeps the warning as an error.
  if(UAVSIM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(uavsim_options INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ompl REQUIRED)
# FFTW (libfftw3-dev): the long-range part of the threat sums at scale (split_sum.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

# uavsim_version.h (UAVSIM_VERSION) from PROJECT_VERSION, for the program and the Python module.
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/uavsim_version.h @ONLY)
add_library(uavsim_version INTERFACE)
target_include_directories(uavsim_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

# Install directories (bin, share, share/doc/uavsim) for src/cli, src/python and
# cmake/install_data.cmake.
include(GNUInstallDirs)

add_subdirectory(src/io)
add_subdirectory(src/planner)
add_subdirectory(src/scenario)
add_subdirectory(src/team)
add_subdirectory(src/sim)
add_subdirectory(src/render)
add_subdirectory(src/figure)
add_subdirectory(src/viewer)
add_subdirectory(src/campaign)
add_subdirectory(src/geo)
add_subdirectory(src/cli)
if(UAVSIM_PYTHON)
  add_subdirectory(src/python)
endif()

include(cmake/install_data.cmake)
# The Debian package (scripts/package.sh): CPack's DEB generator.
include(cmake/packaging.cmake)

if(UAVSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(UAVSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
