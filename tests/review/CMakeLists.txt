# Review tools (issue 11): mermaid/dot/doc goldens of every bundled model, kse diff on hand-made model
# pairs (tests/review/diff/<case>/new against diff/base), kse graph --format svg, kse doc, and the
# staleness of every models/*/README.md generated section. KSE_UPDATE_GOLDENS=1 rewrites the goldens.
add_executable(review_unit_test mermaid_emitter_test.cc model_diff_test.cc doc_page_test.cc)
target_link_libraries(review_unit_test PRIVATE kse_emit kse_model GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(review_unit_test PROPERTIES LABELS unit)

add_executable(review_golden_test review_golden_test.cc)
target_link_libraries(review_golden_test PRIVATE kse_cli kse_test_casefile GTest::gtest_main
                                                 $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(review_golden_test PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      KSE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(review_golden_test PROPERTIES LABELS golden)

find_program(KSE_DOT_PROGRAM dot)
add_executable(review_cli_test review_cli_test.cc)
target_link_libraries(review_cli_test PRIVATE kse_test_casefile GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
add_dependencies(review_cli_test kse)
target_compile_definitions(review_cli_test PRIVATE
  KSE_BINARY="$<TARGET_FILE:kse>"
  KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KSE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  KSE_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  KSE_HAVE_DOT=$<BOOL:${KSE_DOT_PROGRAM}>)
gtest_discover_tests(review_cli_test PROPERTIES LABELS golden)

# Every bundled model's README.md holds the section `kse doc --readme` generates; it must be current
# (KSE_UPDATE_GOLDENS=1 ctest -R Review rewrites it, like every golden of this folder).
file(GLOB _kse_review_models LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/models/*)
list(SORT _kse_review_models)
foreach(model ${_kse_review_models})
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/models/${model})
    add_test(NAME ReviewReadme.${model}_GeneratedSectionIsUpToDate
      COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DMODEL=${PROJECT_SOURCE_DIR}/models/${model}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_check.cmake)
    set_tests_properties(ReviewReadme.${model}_GeneratedSectionIsUpToDate PROPERTIES LABELS golden)
  endif()
endforeach()
