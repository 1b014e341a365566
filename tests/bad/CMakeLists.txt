# tests/bad: broken annotation files, each NAME.kse.yaml with its exact diagnostics in NAME.expected.
set_property(DIRECTORY APPEND PROPERTY LABELS golden)  # every test here (docs/testing.md)
add_executable(kse_bad_annotations_tests bad_annotations_test.cc)
target_link_libraries(kse_bad_annotations_tests PRIVATE kse_cli kse_parse kse_transform kse_test_casefile
                      GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse_bad_annotations_tests PRIVATE KSE_BAD_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(kse_bad_annotations_tests)
