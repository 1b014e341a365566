# Gaia pass tests (text in, dump out), the bundled models' label trees, and the statechart verifier.
set_property(DIRECTORY APPEND PROPERTY LABELS golden)  # every test here (docs/testing.md)
add_executable(kse_gaia_tests gaia_cases_test.cc statechart_verifier_test.cc step_plan_test.cc)
target_link_libraries(kse_gaia_tests PRIVATE kse_parse kse_transform kse_test_casefile GTest::gtest_main
                      $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse_gaia_tests PRIVATE KSE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(kse_gaia_tests)
