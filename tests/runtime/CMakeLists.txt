# Runtime engine tests: one file per rule group of docs/semantics.md, over hand-written tables.
# Every test is named runtime.<Group>.<Rule> and labelled `runtime`: ctest -L runtime (or -R '^runtime\.').
add_executable(kse_runtime_tests
  test_chart.cc
  thesis_charts.cc
  completion_test.cc)
target_link_libraries(kse_runtime_tests PRIVATE kse::runtime GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(kse_runtime_tests TEST_PREFIX "runtime." PROPERTIES LABELS runtime DISCOVERY_TIMEOUT 30)

add_test(NAME runtime.example.wumpie COMMAND kse_runtime_example_wumpie)
set_tests_properties(runtime.example.wumpie PROPERTIES LABELS runtime)
