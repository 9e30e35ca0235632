# One fuzz target per reader (fuzz/<name>_fuzzer.cpp, DCTSYNC_FUZZ_TARGET). With
# DCTSYNC_BUILD_FUZZERS (clang) each is a libFuzzer executable <name>_fuzzer; with the tests all
# of them are also linked, with any compiler, into one replay executable `fuzz_replay` that
# ctest runs over fuzz/corpus/<name> and fuzz/regressions/<name> (the found crashes), so that
# CI guards them without clang.
set(dctsync_fuzz_targets config set pressure_profile design report sweep_resume calibration)
# The structure-aware mutator of each target (none: libFuzzer's byte mutation).
set(dctsync_fuzz_mutator_config json_mutator.cpp)
set(dctsync_fuzz_mutator_pressure_profile json_mutator.cpp)
set(dctsync_fuzz_mutator_set set_mutator.cpp)

# The library each target reads into (the sim targets build without optimize/ and reports/).
set(dctsync_fuzz_library_report dctsync_reports)
set(dctsync_fuzz_library_sweep_resume dctsync_optimize)
set(dctsync_fuzz_library_calibration dctsync_optimize)

add_library(dctsync_fuzz_support STATIC fuzz_support.cpp mutation_support.cpp)
target_link_libraries(dctsync_fuzz_support PUBLIC dctsync_sim)

if(DCTSYNC_BUILD_FUZZERS)
  foreach(name IN LISTS dctsync_fuzz_targets)
    add_executable(${name}_fuzzer ${name}_fuzzer.cpp ${dctsync_fuzz_mutator_${name}})
    target_link_libraries(${name}_fuzzer PRIVATE dctsync_fuzz_support ${dctsync_fuzz_library_${name}})
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(DCTSYNC_BUILD_TESTS)
  list(TRANSFORM dctsync_fuzz_targets APPEND _fuzzer.cpp OUTPUT_VARIABLE target_sources)
  add_executable(fuzz_replay replay_main.cpp ${target_sources})
  target_compile_definitions(fuzz_replay PRIVATE DCTSYNC_FUZZ_REPLAY)
  target_link_libraries(fuzz_replay PRIVATE dctsync_fuzz_support dctsync_reports)
  foreach(name IN LISTS dctsync_fuzz_targets)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME FuzzReplay.${name} COMMAND fuzz_replay ${name} ${inputs})
    set_tests_properties(FuzzReplay.${name} PROPERTIES TIMEOUT 120)
  endforeach()
endif()
