# `kse fmt` tests: the two formatters, the diff, no loss on every bundled file, and the command line
# (including `kse fmt --check` over every bundled model file, so they stay formatted).
add_executable(fmt_tests
  annotations_formatter_test.cc
  bundled_files_test.cc
  editors_test.cc
  line_diff_test.cc
  liveness_formatter_test.cc
  schema_test.cc)
# yaml-cpp directly: the schema tests turn YAML files into JSON values to validate them.
target_link_libraries(fmt_tests PRIVATE kse_cli kse_format kse_parse kse_transform kse_model yaml-cpp GTest::gtest_main
                      $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(fmt_tests PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fmt_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS unit)

set(_fmt_cli ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse>)
set(_fmt_script -P ${CMAKE_CURRENT_SOURCE_DIR}/fmt_cli_test.cmake)
set(_fmt_odd ${CMAKE_CURRENT_SOURCE_DIR}/odd)
set(_fmt_work ${CMAKE_CURRENT_BINARY_DIR}/work)

add_test(NAME fmt.cli.check_lists_the_unformatted_file_with_a_diff_exits_1_and_changes_nothing
         COMMAND ${_fmt_cli} -DWORK=${_fmt_work}/check "-DCOPY=${_fmt_odd}/odd.live^${_fmt_odd}/odd.kse.yaml"
                 "-DARGS=fmt^--check^odd.live^odd.kse.yaml" -DSTATUS=1
                 "-DCONTAINS=would reformat odd.live^would reformat odd.kse.yaml^--- odd.live^+++ odd.live (formatted)^@@ -1,^kse fmt --check: 2 of 2 files would be reformatted"
                 "-DUNCHANGED=odd.live^odd.kse.yaml" ${_fmt_script})
add_test(NAME fmt.cli.rewrites_odd_live_to_its_expected_layout_then_check_passes
         COMMAND ${_fmt_cli} -DWORK=${_fmt_work}/live "-DCOPY=${_fmt_odd}/odd.live" "-DARGS=fmt^odd.live" -DSTATUS=0
                 "-DCONTAINS=reformatted odd.live^kse fmt: 1 of 1 file reformatted"
                 -DCOMPARE=odd.live -DCOMPARE_WITH=${CMAKE_CURRENT_SOURCE_DIR}/expected/odd.live
                 "-DARGS2=fmt^--check^odd.live" -DSTATUS2=0 ${_fmt_script})
add_test(NAME fmt.cli.rewrites_odd_kse_yaml_in_model_order_then_check_passes
         COMMAND ${_fmt_cli} -DWORK=${_fmt_work}/yaml "-DCOPY=${_fmt_odd}/odd.live^${_fmt_odd}/odd.kse.yaml"
                 "-DARGS=fmt^odd.kse.yaml" -DSTATUS=0 -DCOMPARE=odd.kse.yaml
                 -DCOMPARE_WITH=${CMAKE_CURRENT_SOURCE_DIR}/expected/odd.kse.yaml "-DUNCHANGED=odd.live"
                 "-DARGS2=fmt^--check^odd.kse.yaml" -DSTATUS2=0 ${_fmt_script})
add_test(NAME fmt.cli.a_file_with_parse_errors_gets_diagnostics_and_is_left_untouched
         COMMAND ${_fmt_cli} -DWORK=${_fmt_work}/bad
                 "-DCOPY=${CMAKE_CURRENT_SOURCE_DIR}/bad/bad.live^${CMAKE_CURRENT_SOURCE_DIR}/bad/bad.kse.yaml"
                 "-DARGS=fmt^bad.live^bad.kse.yaml" -DSTATUS=1
                 -DEXPECT_FILE=${CMAKE_CURRENT_SOURCE_DIR}/bad/fmt.expected "-DUNCHANGED=bad.live^bad.kse.yaml"
                 ${_fmt_script})
add_test(NAME fmt.cli.rejects_files_that_are_neither_live_nor_kse_yaml
         COMMAND ${_fmt_cli} -DWORK=${_fmt_work}/other "-DCOPY=${PROJECT_SOURCE_DIR}/frameworks/console/profile.yaml"
                 "-DARGS=fmt^profile.yaml" -DSTATUS=1
                 "-DCONTAINS=error: kse fmt formats .live and .kse.yaml files, found 'profile.yaml'"
                 "-DUNCHANGED=profile.yaml" ${_fmt_script})

add_test(NAME fmt.cli.a_new_scaffold_is_already_formatted
         COMMAND ${_fmt_cli} -DWORK=${_fmt_work}/scaffold "-DCOPY=${PROJECT_SOURCE_DIR}/models/hunter/hunter.live"
                 "-DARGS=scaffold^--update^hunter.live" -DSTATUS=0 "-DCONTAINS=kse scaffold: wrote hunter.kse.yaml"
                 "-DARGS2=fmt^--check^hunter.kse.yaml" -DSTATUS2=0 ${_fmt_script})

# Every bundled model file stays formatted: `kse fmt --check` over all of them.
file(GLOB _fmt_bundled RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/models/*/*.live
     ${PROJECT_SOURCE_DIR}/models/*/*.kse.yaml)
list(SORT _fmt_bundled)
add_test(NAME fmt.bundled_model_files_pass_fmt_check COMMAND kse fmt --check ${_fmt_bundled}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models)
# The command-line tests compare kse fmt's output and files with committed ones.
get_property(_fmt_tests DIRECTORY PROPERTY TESTS)
list(FILTER _fmt_tests INCLUDE REGEX "^fmt\\.")
set_tests_properties(${_fmt_tests} PROPERTIES LABELS golden)
