# tests/safety: no code injection into generated C++, and `kse build` output safety (writes only
# inside OUT, leaves OUT as it was on failure, never clobbers files kse did not write).
add_test(NAME safety.HostileNamesAreRejectedAndHostileStringsCompileEscaped
         COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/injection
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/injection -DCXX=${CMAKE_CXX_COMPILER}
                 -DRUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/injection_test.cmake)
set_tests_properties(safety.HostileNamesAreRejectedAndHostileStringsCompileEscaped PROPERTIES TIMEOUT 300)
add_test(NAME safety.BuildWritesOnlyInsideOutAndNeverClobbersUserFiles
         COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DMODEL=${PROJECT_SOURCE_DIR}/models/behavior
                 -DPROFILES=${CMAKE_CURRENT_SOURCE_DIR}/profiles -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.cmake)
set_tests_properties(safety.BuildWritesOnlyInsideOutAndNeverClobbersUserFiles PROPERTIES TIMEOUT 120)

# Timer edge cases beyond tests/runtime/timers_test.cc, on the runtime's own test charts.
add_executable(kse_clock_edges_tests clock_edges_test.cc ${PROJECT_SOURCE_DIR}/tests/runtime/test_chart.cc)
target_include_directories(kse_clock_edges_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
target_link_libraries(kse_clock_edges_tests PRIVATE kse::runtime GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(kse_clock_edges_tests TEST_PREFIX "safety.")

# `kse build` killed (SIGKILL through the test-only KSE_TEST_CRASH_AT hook) at every step of a swap,
# of an in-place write and on a mount point, and four builds racing on one OUT for 200 rounds
# (25 under the sanitizers; KSE_RACE_ROUNDS changes it): after each, every user file is there with
# its last content.
add_executable(kse_output_crash_tests output_crash_test.cc)
target_link_libraries(kse_output_crash_tests PRIVATE GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
add_dependencies(kse_output_crash_tests kse)
target_compile_definitions(kse_output_crash_tests PRIVATE KSE_BINARY="$<TARGET_FILE:kse>"
                           KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KSE_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# Under the sanitizers each kse run is about ten times slower: 25 rounds keep the race in ~60 s there.
if(KSE_SANITIZE)
  set(_kse_race_rounds 25)
else()
  set(_kse_race_rounds 200)
endif()
gtest_discover_tests(kse_output_crash_tests TEST_PREFIX "safety."
                     PROPERTIES TIMEOUT 240 ENVIRONMENT "KSE_RACE_ROUNDS=${_kse_race_rounds}")
