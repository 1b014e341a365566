# Profile reader and profile lookup tests.
set_property(DIRECTORY APPEND PROPERTY LABELS unit)  # every test here (docs/testing.md)
add_executable(profile_loader_test profile_loader_test.cc cpp_names_test.cc)
target_link_libraries(profile_loader_test PRIVATE kse_parse kse_model GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(profile_loader_test PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(profile_loader_test)
