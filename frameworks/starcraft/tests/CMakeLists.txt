# Tests of the BWAPI stand-in (the mini-RTS), the runner, and the reference bots' outcomes.
add_executable(starcraft_standin_test mini_rts_test.cc filters_test.cc)
target_link_libraries(starcraft_standin_test PRIVATE kse_bwapi_host kse_starcraft_economy GTest::gtest_main
  $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(starcraft_standin_test)

add_executable(starcraft_bots_test bots_test.cc)
target_link_libraries(starcraft_bots_test PRIVATE kse_bwapi_host kse_starcraft_economy GTest::gtest_main
  $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(starcraft_bots_test)

# The reference bots as a loadable module (run by bwapi_standin_run --module) and as a linked-in host.
add_library(starcraft_thesis_bot MODULE bot_modules.cc)
target_compile_definitions(starcraft_thesis_bot PRIVATE KSE_REFERENCE_BOT=ThesisBot)
target_link_libraries(starcraft_thesis_bot PRIVATE kse_bwapi_standin kse_starcraft_economy $<BUILD_INTERFACE:kse_warnings>)
add_executable(starcraft_macro_host bot_modules.cc)
target_compile_definitions(starcraft_macro_host PRIVATE KSE_REFERENCE_BOT=MacroBot)
target_link_libraries(starcraft_macro_host PRIVATE kse_bwapi_host_main kse_starcraft_economy $<BUILD_INTERFACE:kse_warnings>)

add_test(NAME starcraft_runner_loads_thesis_module_and_workers_mine
  COMMAND bwapi_standin_run --module $<TARGET_FILE:starcraft_thesis_bot> --frames 2400 --interval 480)
set_tests_properties(starcraft_runner_loads_thesis_module_and_workers_mine PROPERTIES
  PASS_REGULAR_EXPRESSION "end: frame 2400, [1-9][0-9][0-9]+ minerals gathered, 4 workers \\(0 idle\\)")
add_test(NAME starcraft_host_with_linked_macro_bot_grows_to_forty_workers
  COMMAND starcraft_macro_host --frames 14400 --interval 2400)
set_tests_properties(starcraft_host_with_linked_macro_bot_grows_to_forty_workers PROPERTIES
  PASS_REGULAR_EXPRESSION "end: frame 14400, [0-9]+ minerals gathered, (4[0-9]|[5-9][0-9]) workers \\(0 idle\\)")
add_test(NAME starcraft_runner_rejects_unknown_option COMMAND bwapi_standin_run --bogus)
set_tests_properties(starcraft_runner_rejects_unknown_option PROPERTIES WILL_FAIL TRUE)
add_test(NAME starcraft_runner_reports_missing_module COMMAND bwapi_standin_run --module /nonexistent/libbot.so)
set_tests_properties(starcraft_runner_reports_missing_module PROPERTIES WILL_FAIL TRUE)

add_executable(starcraft_profile_test profile_test.cc)
target_compile_definitions(starcraft_profile_test PRIVATE KSE_STARCRAFT_DIR="${PROJECT_SOURCE_DIR}/frameworks/starcraft")
target_link_libraries(starcraft_profile_test PRIVATE kse_parse GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(starcraft_profile_test)
