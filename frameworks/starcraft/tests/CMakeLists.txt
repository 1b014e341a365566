# Tests of the BWAPI stand-in (the mini-RTS), the runner, and the reference bots' outcomes.
add_executable(starcraft_standin_test mini_rts_test.cc filters_test.cc)
target_link_libraries(starcraft_standin_test PRIVATE kse_bwapi_host kse_starcraft_economy GTest::gtest_main
  $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(starcraft_standin_test PROPERTIES LABELS unit)

add_executable(starcraft_bots_test bots_test.cc)
target_link_libraries(starcraft_bots_test PRIVATE kse_bwapi_host kse_starcraft_economy GTest::gtest_main
  $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(starcraft_bots_test PROPERTIES LABELS unit)

# The reference bots as a loadable module (run by bwapi_standin_run --module) and as a linked-in host.
add_library(starcraft_thesis_bot MODULE bot_modules.cc)
target_compile_definitions(starcraft_thesis_bot PRIVATE KSE_REFERENCE_BOT=ThesisBot)
target_link_libraries(starcraft_thesis_bot PRIVATE kse_bwapi_standin kse_starcraft_economy $<BUILD_INTERFACE:kse_warnings>)
add_executable(starcraft_macro_host bot_modules.cc)
target_compile_definitions(starcraft_macro_host PRIVATE KSE_REFERENCE_BOT=MacroBot)
target_link_libraries(starcraft_macro_host PRIVATE kse_bwapi_host_main kse_starcraft_economy $<BUILD_INTERFACE:kse_warnings>)

# The outcome limits every bot is held to (bots_test.cc has the same numbers; see the README).
set(KSE_STARCRAFT_OUTCOME_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_outcome.cmake)
add_test(NAME starcraft_runner_loads_thesis_module_and_workers_mine
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:bwapi_standin_run>
    "-DARGS=--module|$<TARGET_FILE:starcraft_thesis_bot>|--frames|2400|--quiet"
    -DMIN_WORKERS=4 -DMAX_IDLE=24 -DMIN_GATHERED=600 -P ${KSE_STARCRAFT_OUTCOME_CHECK})
add_test(NAME starcraft_host_with_linked_macro_bot_reaches_forty_workers
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:starcraft_macro_host> "-DARGS=--frames|14400|--quiet"
    -DMIN_WORKERS=40 -DMAX_IDLE=24 -DMAX_BLOCK=240 -P ${KSE_STARCRAFT_OUTCOME_CHECK})
add_test(NAME starcraft_outcome_check_fails_a_bot_below_the_limits
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:bwapi_standin_run>
    "-DARGS=--module|$<TARGET_FILE:starcraft_thesis_bot>|--frames|2400|--quiet"
    -DMIN_WORKERS=40 -P ${KSE_STARCRAFT_OUTCOME_CHECK})
set_tests_properties(starcraft_outcome_check_fails_a_bot_below_the_limits PROPERTIES WILL_FAIL TRUE)
add_test(NAME starcraft_runner_rejects_unknown_option COMMAND bwapi_standin_run --bogus)
set_tests_properties(starcraft_runner_rejects_unknown_option PROPERTIES WILL_FAIL TRUE)
add_test(NAME starcraft_runner_reports_missing_module COMMAND bwapi_standin_run --module /nonexistent/libbot.so)
set_tests_properties(starcraft_runner_reports_missing_module PROPERTIES WILL_FAIL TRUE)

add_executable(starcraft_profile_test profile_test.cc)
target_compile_definitions(starcraft_profile_test PRIVATE KSE_STARCRAFT_DIR="${PROJECT_SOURCE_DIR}/frameworks/starcraft")
target_link_libraries(starcraft_profile_test PRIVATE kse_parse GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(starcraft_profile_test PROPERTIES LABELS unit)

# The generated bots (kse build --framework starcraft) built by CMake and held to the same limits,
# both as the generated project's host and as a module loaded through newAIModule/gameInit.
add_test(NAME starcraft_generated_starcraft_bot_keeps_workers_mining
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generated_bot_build.sh $<TARGET_FILE:kse> $<TARGET_FILE:bwapi_standin_run>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated_starcraft_bot starcraft_bot 2400
    "-DMIN_WORKERS=4 -DMAX_IDLE=24 -DMIN_GATHERED=600" "${KSE_SANITIZE}")
add_test(NAME starcraft_generated_macro_bot_reaches_forty_workers_without_supply_blocks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generated_bot_build.sh $<TARGET_FILE:kse> $<TARGET_FILE:bwapi_standin_run>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated_macro_bot macro_bot 14400
    "-DMIN_WORKERS=40 -DMAX_IDLE=24 -DMAX_BLOCK=240" "${KSE_SANITIZE}")
set_tests_properties(starcraft_generated_starcraft_bot_keeps_workers_mining
  starcraft_generated_macro_bot_reaches_forty_workers_without_supply_blocks PROPERTIES TIMEOUT 300)
# The runner and the bots as programs, and the generated bots' builds.
set_tests_properties(starcraft_runner_loads_thesis_module_and_workers_mine
  starcraft_host_with_linked_macro_bot_reaches_forty_workers starcraft_outcome_check_fails_a_bot_below_the_limits
  starcraft_runner_rejects_unknown_option starcraft_runner_reports_missing_module PROPERTIES LABELS e2e)
# The generated hosts also run in the sanitizer build (`sanitize`, docs/testing.md).
set_tests_properties(starcraft_generated_starcraft_bot_keeps_workers_mining
  starcraft_generated_macro_bot_reaches_forty_workers_without_supply_blocks PROPERTIES LABELS "e2e;sanitize"
  COST 300)  # long: ctest -j starts them early on a clean clone
