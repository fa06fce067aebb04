# The sources are formatted as .clang-format says (Google style, 100 columns): clang-format
# --dry-run -Werror over every C++ file of src, tests and bench. To format: scripts/format.sh.
# Run as: cmake -DROOT=<source dir> -DCLANG_FORMAT=<program> -P formatted.cmake (the ctest
# Layout.SourcesAreFormatted).
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format not found (scripts/install-deps.sh installs it)")
endif()
file(GLOB_RECURSE sources ${ROOT}/src/*.h ${ROOT}/src/*.cpp ${ROOT}/tests/*.h ${ROOT}/tests/*.cpp
     ${ROOT}/bench/*.h ${ROOT}/bench/*.cpp)
list(SORT sources)
execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run -Werror ${sources}
                WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE status ERROR_VARIABLE report)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "sources not formatted (scripts/format.sh formats them):\n${report}")
endif()
list(LENGTH sources count)
message(STATUS "formatted: ${count} files")
