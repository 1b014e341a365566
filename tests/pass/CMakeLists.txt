# Pass tests: the pass manager (order, stops, the verifier between passes) and `kse check --dump-after PASS`
# golden cases, one file per pass (NAME.cases, with '_' for '-': the model in, the dump and diagnostics out).
add_executable(kse_pass_tests pass_manager_test.cc dump_after_test.cc)
target_link_libraries(kse_pass_tests PRIVATE kse_cli kse_transform kse_test_casefile GTest::gtest_main
                      $<BUILD_INTERFACE:kse_warnings>)
add_dependencies(kse_pass_tests kse)
target_compile_definitions(kse_pass_tests PRIVATE
  KSE_BINARY="$<TARGET_FILE:kse>"
  KSE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  KSE_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(kse_pass_tests PROPERTIES LABELS golden)  # the dump goldens and the CLI (docs/testing.md)
