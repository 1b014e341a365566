# Profile reader and profile lookup tests.
set_property(DIRECTORY APPEND PROPERTY LABELS unit)  # every test here (docs/testing.md)
add_executable(profile_loader_test profile_loader_test.cc cpp_names_test.cc)
target_link_libraries(profile_loader_test PRIVATE kse_parse kse_model GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(profile_loader_test PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(profile_loader_test)

# The console's stand-ins for another framework (profile/framework_mock.h).
add_executable(framework_mock_test framework_mock_test.cc)
target_link_libraries(framework_mock_test PRIVATE kse_profile kse_parse GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(framework_mock_test)

# The profile module: one loader, glue templates beside a profile, the embedded console, build reuse.
add_executable(profile_search_test profile_search_test.cc)
target_link_libraries(profile_search_test PRIVATE kse_profile GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(profile_search_test PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           KSE_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(profile_search_test)
