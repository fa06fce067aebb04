# Test suites mirror src/. Labels: unit (planner), sim, golden (render images).
function(uavsim_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main uavsim_options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # sanitized.h
  uavsim_sanitizer_defaults(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(planner)
add_subdirectory(scenario)
add_subdirectory(team)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(figure)
add_subdirectory(cli)
add_subdirectory(compare)
add_subdirectory(viewer)
add_subdirectory(campaign)
add_subdirectory(slurm)
add_subdirectory(python)
add_subdirectory(geo)
add_subdirectory(fuzz)

# The layout's rules (docs/architecture.md): the planner's rooms are internal to it.
add_test(NAME Layout.PlannerRoomsAreInternal
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/layout/planner_rooms.cmake)
set_tests_properties(Layout.PlannerRoomsAreInternal PROPERTIES LABELS unit)
add_test(NAME Layout.HabitsHold
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/layout/habits.cmake)
set_tests_properties(Layout.HabitsHold PROPERTIES LABELS unit)
# Each class is implemented in the file of its header (python3: Debian's, always there).
find_program(UAVSIM_PYTHON3 NAMES python3)
if(UAVSIM_PYTHON3)
  add_test(NAME Layout.OneClassOneHeader
           COMMAND ${UAVSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/layout/one_class_one_header.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(Layout.OneClassOneHeader PROPERTIES LABELS unit)
endif()
# docs/planner.md's toy method still fits the registry (scripts/try-toy-method.sh builds it).
find_program(UAVSIM_GIT NAMES git)
if(UAVSIM_GIT)
  add_test(NAME Layout.ToyMethodPatchApplies
           COMMAND ${UAVSIM_GIT} apply --check tests/planner/toy_method.patch
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Layout.ToyMethodPatchApplies PROPERTIES LABELS unit)
endif()
find_program(UAVSIM_CLANG_FORMAT NAMES clang-format clang-format-14)
add_test(NAME Layout.SourcesAreFormatted
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${UAVSIM_CLANG_FORMAT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/formatted.cmake)
set_tests_properties(Layout.SourcesAreFormatted PROPERTIES LABELS unit)
