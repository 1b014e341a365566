# tests/hostile: hostile inputs with their exact diagnostics (committed small cases in cases/, big
# ones generated at test time with expectations in generated/). KSE_UPDATE_GOLDENS=1 rewrites them.
set_property(DIRECTORY APPEND PROPERTY LABELS golden)  # every test here (docs/testing.md)
add_executable(kse_hostile_tests hostile_test.cc)
target_link_libraries(kse_hostile_tests PRIVATE kse_cli kse_parse kse_transform kse_test_casefile
                      GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse_hostile_tests PRIVATE KSE_HOSTILE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           KSE_HOSTILE_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
gtest_discover_tests(kse_hostile_tests PROPERTIES TIMEOUT 120)
