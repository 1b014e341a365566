# End-to-end tests of the kse binary: exit statuses, exact diagnostics, graph goldens.
add_executable(kse_cli_tests cli_test.cc)
target_link_libraries(kse_cli_tests PRIVATE kse_test_casefile GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
add_dependencies(kse_cli_tests kse)
target_compile_definitions(kse_cli_tests PRIVATE
  KSE_BINARY="$<TARGET_FILE:kse>"
  KSE_VERSION="${PROJECT_VERSION}"
  KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KSE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  KSE_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(kse_cli_tests PROPERTIES LABELS golden)

# --profile-path reaches the type checks of the pipeline (a framework only in a temporary folder).
add_test(NAME Cli.ProfilePathReachesThePipelineTypeChecks
  COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/profile_path
    -P ${CMAKE_CURRENT_SOURCE_DIR}/profile_path_test.cmake)
set_tests_properties(Cli.ProfilePathReachesThePipelineTypeChecks PROPERTIES LABELS e2e)

# Inputs a new user writes: misnamed annotations files; big models under a CPU-time limit (not timed).
add_executable(kse_model_input_tests model_input_test.cc)
target_link_libraries(kse_model_input_tests PRIVATE kse_test_casefile GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
add_dependencies(kse_model_input_tests kse)
target_compile_definitions(kse_model_input_tests PRIVATE
  KSE_BINARY="$<TARGET_FILE:kse>"
  KSE_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(kse_model_input_tests PROPERTIES TIMEOUT 300 LABELS e2e)
