# tests/safety: no code injection into generated C++, and `kse build` output safety (writes only
# inside OUT, leaves OUT as it was on failure, never clobbers files kse did not write).
find_program(KSE_SAFETY_CLANGXX clang++)
add_test(NAME safety.HostileNamesAreRejectedAndHostileStringsCompileEscaped
         COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/injection
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/injection -DCXX=${CMAKE_CXX_COMPILER} -DCLANGXX=${KSE_SAFETY_CLANGXX}
                 -DRUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/injection_test.cmake)
set_tests_properties(safety.HostileNamesAreRejectedAndHostileStringsCompileEscaped PROPERTIES TIMEOUT 300 LABELS e2e)
add_test(NAME safety.BuildWritesOnlyInsideOutAndNeverClobbersUserFiles
         COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DMODEL=${PROJECT_SOURCE_DIR}/models/behavior
                 -DPROFILES=${CMAKE_CURRENT_SOURCE_DIR}/profiles -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.cmake)
set_tests_properties(safety.BuildWritesOnlyInsideOutAndNeverClobbersUserFiles PROPERTIES TIMEOUT 120 LABELS e2e)

# Timer edge cases beyond tests/runtime/timers_test.cc, on the runtime's own test charts.
add_executable(kse_clock_edges_tests clock_edges_test.cc ${PROJECT_SOURCE_DIR}/tests/runtime/test_chart.cc)
target_include_directories(kse_clock_edges_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
target_link_libraries(kse_clock_edges_tests PRIVATE kse::runtime kse_transform GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(kse_clock_edges_tests TEST_PREFIX "safety." PROPERTIES LABELS unit)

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
                     PROPERTIES TIMEOUT 240 ENVIRONMENT "KSE_RACE_ROUNDS=${_kse_race_rounds}" LABELS e2e)
# `sanitize`: also run in the sanitizer build (docs/testing.md), kse itself killed and raced there.
include(KseTestLabels)
kse_label_discovered_tests(kse_output_crash_tests sanitize)

# The naming rule, fuzzed: seeded random identifiers through `kse check`; what it accepts must build
# and compile with g++ and clang++ (tests/safety/names_fuzz_test.cc). About 40 s of compilers.
add_executable(kse_names_fuzz_test names_fuzz_test.cc)
target_link_libraries(kse_names_fuzz_test PRIVATE GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse_names_fuzz_test PRIVATE
  KSE_BIN="$<TARGET_FILE:kse>" KSE_CXX="${CMAKE_CXX_COMPILER}" KSE_CLANGXX="${KSE_SAFETY_CLANGXX}"
  KSE_RUNTIME_INCLUDE="${PROJECT_SOURCE_DIR}/runtime/include" KSE_FUZZ_WORK="${CMAKE_CURRENT_BINARY_DIR}/names_fuzz")
add_dependencies(kse_names_fuzz_test kse)
gtest_discover_tests(kse_names_fuzz_test TEST_PREFIX "safety." PROPERTIES TIMEOUT 300 LABELS e2e)

# Expressions at the parser's limits compile with g++ and clang++ (bracket depth), and a run-time
# zero divisor is a reported error in a generated host, not SIGFPE (tests/safety/expression_limits_test.cc).
# The host links the runtime as built here: under KSE_SANITIZE it is instrumented, and so is the host.
set(KSE_SAFETY_HOST_FLAGS "")
if(KSE_SANITIZE)
  set(KSE_SAFETY_HOST_FLAGS "-fsanitize=${KSE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all")
endif()
add_executable(kse_expression_limits_test expression_limits_test.cc)
target_link_libraries(kse_expression_limits_test PRIVATE GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse_expression_limits_test PRIVATE
  KSE_BIN="$<TARGET_FILE:kse>" KSE_CXX="${CMAKE_CXX_COMPILER}" KSE_CLANGXX="${KSE_SAFETY_CLANGXX}"
  KSE_RUNTIME_INCLUDE="${PROJECT_SOURCE_DIR}/runtime/include" KSE_RUNTIME_LIB="$<TARGET_FILE:kse_runtime>"
  KSE_HOST_FLAGS="${KSE_SAFETY_HOST_FLAGS}"
  KSE_TEST_WORK="${CMAKE_CURRENT_BINARY_DIR}/expression_limits")
add_dependencies(kse_expression_limits_test kse kse_runtime)
gtest_discover_tests(kse_expression_limits_test TEST_PREFIX "safety." PROPERTIES TIMEOUT 300 LABELS e2e)
kse_label_discovered_tests(kse_expression_limits_test sanitize)  # the host instrumented
