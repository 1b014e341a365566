# Annotation tests: the transition-expression parser, the .kse.yaml loader, binding and the checks.
add_executable(annotations_tests
  annotations_loader_test.cc
  bind_annotations_test.cc
  check_behavior_test.cc
  check_structure_test.cc
  check_types_test.cc
  model_types_test.cc
  scaffold_test.cc
  trans_expr_parser_test.cc)
target_link_libraries(annotations_tests PRIVATE kse_cli kse_parse kse_transform kse_model GTest::gtest_main
                      $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(annotations_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)

# Command-line tests of `kse check` and `kse scaffold` (exit status and exact output).
set(_kse_cli_test ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse>)
set(_kse_in_source -DWORK_DIR=${PROJECT_SOURCE_DIR})
set(_kse_in_build -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR})
set(_kse_models wumpie LogicalAgent starcraft_bot behavior Goalie)
set(_kse_model_dirs)
foreach(m ${_kse_models})
  list(APPEND _kse_model_dirs models/${m})
endforeach()
string(REPLACE ";" "^" _kse_model_args "check;--werror;${_kse_model_dirs}")
add_test(NAME annotations.cli.bundled_models_check_clean_with_werror
         COMMAND ${_kse_cli_test} ${_kse_in_source} "-DARGS=${_kse_model_args}" -DSTATUS=0 "-DEXPECT=0 errors, 0 warnings\n"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
add_test(NAME annotations.cli.check_werror_turns_warnings_into_errors_and_fails
         COMMAND ${_kse_cli_test} ${_kse_in_build} "-DARGS=check^--werror^bad_model" -DSTATUS=1
                 -DEXPECT_FILE=${CMAKE_CURRENT_SOURCE_DIR}/update/wumpie_bad.expected
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_model
                 "-DCOPY=${PROJECT_SOURCE_DIR}/models/wumpie/wumpie.live^${CMAKE_CURRENT_SOURCE_DIR}/update/wumpie.kse.yaml"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
add_test(NAME annotations.cli.scaffold_update_inserts_missing_keys_and_keeps_the_rest
         COMMAND ${_kse_cli_test} ${_kse_in_build} "-DARGS=scaffold^--update^update/behavior.kse.yaml" -DSTATUS=0
                 "-DEXPECT_FILE=${CMAKE_CURRENT_SOURCE_DIR}/update/behavior_update.expected"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/update
                 "-DCOPY=${PROJECT_SOURCE_DIR}/models/behavior/behavior.live^${CMAKE_CURRENT_SOURCE_DIR}/update/behavior.kse.yaml"
                 -DCOMPARE=${CMAKE_CURRENT_BINARY_DIR}/update/behavior.kse.yaml
                 -DCOMPARE_WITH=${CMAKE_CURRENT_SOURCE_DIR}/update/behavior.expected.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
add_test(NAME annotations.cli.scaffold_prints_the_wumpie_skeleton
         COMMAND ${_kse_cli_test} ${_kse_in_source} "-DARGS=scaffold^models/wumpie" -DSTATUS=0
                 -DEXPECT_FILE=${CMAKE_CURRENT_SOURCE_DIR}/update/wumpie_scaffold.expected
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
set_tests_properties(annotations.cli.bundled_models_check_clean_with_werror
  annotations.cli.check_werror_turns_warnings_into_errors_and_fails
  annotations.cli.scaffold_update_inserts_missing_keys_and_keeps_the_rest
  annotations.cli.scaffold_prints_the_wumpie_skeleton PROPERTIES LABELS golden)
