# Habits the sources keep (docs/architecture.md, "Habits"): pi is std::numbers::pi (C++20, the
# same double as M_PI, which is POSIX rather than C++ and needs _USE_MATH_DEFINES elsewhere); no
# comment cites a file outside the repository (the paper's reading notes are
# docs/paper-notes.md) or a work item ("issue 8") the next engineer cannot open; "optimise", the
# project's British spelling, in names and prose alike (libraries' API names stay theirs); CI's
# builds with warnings as errors.
# Run as: cmake -DROOT=<source dir> -P habits.cmake (the ctest Layout.HabitsHold).
file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/src/*.h ${ROOT}/src/*.cpp ${ROOT}/tests/*.h
     ${ROOT}/tests/*.cpp ${ROOT}/bench/*.h ${ROOT}/bench/*.cpp)
set(offences "")
foreach(f IN LISTS sources)
  file(STRINGS ${ROOT}/${f} lines REGEX "(^|[^A-Za-z0-9_])M_PI([^A-Za-z0-9_]|$)")
  foreach(line IN LISTS lines)
    string(APPEND offences "  ${f}: M_PI where the sources use std::numbers::pi: ${line}\n")
  endforeach()
  file(STRINGS ${ROOT}/${f} lines REGEX "NOTES\\.md|\\.\\./shared/|[Ii]ssue [0-9]+")
  foreach(line IN LISTS lines)
    string(APPEND offences "  ${f}: a reference outside the repository: ${line}\n")
  endforeach()
  file(STRINGS ${ROOT}/${f} lines REGEX "[Oo]ptimiz")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "DoNotOptimize|OptimizationObjective")
      string(APPEND offences "  ${f}: 'optimiz' where the project spells 'optimis': ${line}\n")
    endif()
  endforeach()
endforeach()
# CI's builds treat warnings as errors: each script that configures one asks for it.
foreach(script scripts/test.sh scripts/test-sanitized.sh scripts/fuzz.sh)
  file(READ ${ROOT}/${script} text)
  if(NOT text MATCHES "-DUAVSIM_WERROR=ON")
    string(APPEND offences "  ${script}: configures a CI build without -DUAVSIM_WERROR=ON\n")
  endif()
endforeach()
if(offences)
  message(FATAL_ERROR "habits broken:\n${offences}")
endif()
message(STATUS "habits: hold (${ROOT})")
