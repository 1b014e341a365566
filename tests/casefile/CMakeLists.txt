# Shared helpers for golden/case-file tests (tests/liveness, tests/gaia, tests/cli).
add_library(kse_test_casefile STATIC case_file.cc)
target_include_directories(kse_test_casefile PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kse_test_casefile PRIVATE $<BUILD_INTERFACE:kse_warnings>)
