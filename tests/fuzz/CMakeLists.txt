# Fuzz targets (docs/fuzzing.md). Each target is one file defining LLVMFuzzerTestOneInput.
# - With UAVSIM_FUZZ (a clang build, scripts/fuzz.sh): libFuzzer binaries fuzz_<name>.
# - Always: fuzz_<name>_replay, the same target run once on every seed and regression input, a
#   ctest of the ordinary (and the sanitized) g++ build.
set(UAVSIM_FUZZ_TARGETS loader planner world)
set(UAVSIM_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

foreach(name IN LISTS UAVSIM_FUZZ_TARGETS)
  if(UAVSIM_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE uavsim_sim uavsim_options)
    uavsim_sanitizer_defaults(fuzz_${name})
  else()
    add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE uavsim_sim uavsim_options)
    uavsim_sanitizer_defaults(fuzz_${name}_replay)
    add_test(NAME FuzzReplay.${name}
             COMMAND fuzz_${name}_replay ${UAVSIM_FUZZ_DIR}/corpus/${name}
                     ${UAVSIM_FUZZ_DIR}/regressions/${name})
    set_tests_properties(FuzzReplay.${name} PROPERTIES LABELS unit)
  endif()
endforeach()
