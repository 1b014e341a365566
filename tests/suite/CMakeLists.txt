# Checks of the test suite itself: every test has one category label (docs/testing.md "Labels").
add_test(NAME suite.Labels.EveryTestHasExactlyOneCategoryLabel
  COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    "-DCATEGORIES=unit^golden^e2e^fuzz" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_labels.cmake)
set_tests_properties(suite.Labels.EveryTestHasExactlyOneCategoryLabel PROPERTIES LABELS unit)
