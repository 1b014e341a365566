# Runtime engine tests: one file per rule group of docs/semantics.md, over hand-built tables whose
# step plan is the generator's (test_chart.cc runs kse::PlanSteps, hence kse_transform).
# Every test is named runtime.<Group>.<Rule> and labelled `runtime`: ctest -L runtime (or -R '^runtime\.').
# The threaded runner under TSan: tools/run-tests builds this target with -DKSE_SANITIZE=thread.
set_property(DIRECTORY APPEND PROPERTY LABELS unit)  # every test here (docs/testing.md)
add_executable(kse_runtime_tests
  test_chart.cc
  thesis_charts.cc
  and_states_test.cc
  arithmetic_test.cc
  chart_validation_test.cc
  choice_test.cc
  completion_test.cc
  configuration_store_test.cc
  entry_exit_order_test.cc
  events_and_messages_test.cc
  livelock_test.cc
  multiple_instances_test.cc
  observer_test.cc
  priority_test.cc
  sizeof_test.cc
  test_hook_test.cc
  thesis_models_test.cc
  threaded_runner_test.cc
  timers_test.cc)
target_link_libraries(kse_runtime_tests PRIVATE kse::runtime kse_transform GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(kse_runtime_tests TEST_PREFIX "runtime." PROPERTIES LABELS runtime DISCOVERY_TIMEOUT 30)

# The allocation test replaces the global operator new: it gets a binary of its own.
add_executable(kse_runtime_alloc_tests test_chart.cc thesis_charts.cc allocations_test.cc)
target_link_libraries(kse_runtime_alloc_tests PRIVATE kse::runtime kse_transform GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(kse_runtime_alloc_tests TEST_PREFIX "runtime." PROPERTIES LABELS runtime DISCOVERY_TIMEOUT 30)

add_test(NAME runtime.example.wumpie COMMAND kse_runtime_example_wumpie)
set_tests_properties(runtime.example.wumpie PROPERTIES LABELS runtime)

# Every rule of docs/semantics.md names tests, and those tests exist.
add_test(NAME runtime.semantics_doc_names_existing_tests
  COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/semantics.md
          "-DBINARIES=$<TARGET_FILE:kse_runtime_tests>;$<TARGET_FILE:kse_runtime_alloc_tests>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_semantics_doc.cmake)
set_tests_properties(runtime.semantics_doc_names_existing_tests PROPERTIES LABELS runtime)

# Compile-fail tests: each file must compile as is and must fail with -DKSE_COMPILE_FAIL, so a
# failure for an unrelated reason (a typo, a missing header) shows up in the control test.
foreach(name guard_cannot_raise guard_of_other_blackboard machine_not_copyable)
  set(_src ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/${name}.cc)
  set(_cmd ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/runtime/include ${_src})
  add_test(NAME runtime.compile_fail.${name}.control COMMAND ${_cmd})
  add_test(NAME runtime.compile_fail.${name} COMMAND ${_cmd} -DKSE_COMPILE_FAIL)
  set_tests_properties(runtime.compile_fail.${name}.control PROPERTIES LABELS runtime)
  set_tests_properties(runtime.compile_fail.${name} PROPERTIES LABELS runtime WILL_FAIL TRUE)
endforeach()
