# Annotation tests: the transition-expression parser, the .kse.yaml loader, binding and the checks.
add_executable(annotations_tests
  annotations_loader_test.cc
  bind_annotations_test.cc
  check_behavior_test.cc
  check_structure_test.cc
  check_types_test.cc
  scaffold_test.cc
  trans_expr_parser_test.cc)
target_link_libraries(annotations_tests PRIVATE kse_cli kse_parse kse_transform kse_model GTest::gtest_main
                      $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(annotations_tests DISCOVERY_TIMEOUT 30)
