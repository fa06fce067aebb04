# The planner's rooms (src/planner/<room>/) are internal to it: the rest of the program includes
# only the public headers of src/planner itself. The planner's own tests (tests/planner), the
# comparison of its methods (tests/compare) and its benchmarks (bench/) look inside on purpose.
# Run as: cmake -DROOT=<source dir> -P planner_rooms.cmake (the ctest Layout.PlannerRoomsAreInternal).
file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/src/*.h ${ROOT}/src/*.cpp ${ROOT}/tests/*.h
     ${ROOT}/tests/*.cpp ${ROOT}/bench/*.h ${ROOT}/bench/*.cpp)
set(allowed "^(src/planner|tests/planner|tests/compare|bench)/")
set(offences "")
foreach(f IN LISTS sources)
  if(f MATCHES "${allowed}")
    continue()
  endif()
  file(STRINGS ${ROOT}/${f} lines REGEX "#include \"planner/[a-z_]+/")
  foreach(line IN LISTS lines)
    string(APPEND offences "  ${f}: ${line}\n")
  endforeach()
endforeach()
if(offences)
  message(FATAL_ERROR "code outside the planner includes its internal rooms (include a public "
                      "header of src/planner instead, docs/architecture.md):\n${offences}")
endif()
message(STATUS "planner rooms: no include from outside (${ROOT})")
