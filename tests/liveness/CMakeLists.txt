# Liveness parser tests: AST and diagnostic goldens, hostile-depth cases, the ANTLR tool/runtime check.
add_executable(kse_liveness_tests liveness_cases_test.cc utf8_test.cc)
target_link_libraries(kse_liveness_tests PRIVATE kse_parse kse_test_casefile GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse_liveness_tests PRIVATE KSE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(kse_liveness_tests PROPERTIES LABELS golden)

# Links the generated parser directly, on purpose: this is the one test that may see ANTLR types.
add_executable(kse_antlr_runtime_tests antlr_runtime_test.cc)
target_link_libraries(kse_antlr_runtime_tests PRIVATE kse_grammar GTest::gtest_main)
gtest_discover_tests(kse_antlr_runtime_tests PROPERTIES LABELS unit)
