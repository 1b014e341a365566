# Tests of the SimSpark framework: parser on recorded real messages, framing, world model, skills,
# and whole agents against the stand-in server on 127.0.0.1.
find_package(GTest REQUIRED)  # frameworks/ is configured before tests/ finds it
include(GoogleTest)
add_executable(kse_simspark_tests
  sexp_test.cc
  perception_test.cc
  framing_test.cc
  world_model_test.cc
  motion_test.cc
  standin_test.cc
  standin_say_test.cc
  agent_test.cc
  team_messages_test.cc
  # The hub link's tests drive hand-built charts (the runtime tests' ChartBuilder).
  ${PROJECT_SOURCE_DIR}/tests/runtime/test_chart.cc)
target_include_directories(kse_simspark_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
target_link_libraries(kse_simspark_tests PRIVATE kse_simspark_standin_lib kse::runtime kse_transform GTest::gtest_main
  $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse_simspark_tests PRIVATE
  KSE_SIMSPARK_RECORDED="${CMAKE_CURRENT_SOURCE_DIR}/recorded")
gtest_discover_tests(kse_simspark_tests TEST_PREFIX simspark. PROPERTIES TIMEOUT 60 LABELS unit)

# The two programs as a user runs them: separate processes, the agent's command-line options.
add_test(NAME simspark.AgentProgramReachesTheBallAgainstTheStandinProgram
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/agent_vs_standin.sh
    $<TARGET_FILE:kse_simspark_standin> $<TARGET_FILE:kse_simspark_agent>
    --team KSE --unum 1 --beam -4,2,-90)
set_tests_properties(simspark.AgentProgramReachesTheBallAgainstTheStandinProgram
  PROPERTIES TIMEOUT 60 LABELS e2e)

# tools/team.sh starts three agents together and they all end cleanly when the server stops.
add_test(NAME simspark.TeamLauncherRunsThreeAgentsAgainstTheStandinProgram
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/team_vs_standin.sh
    $<TARGET_FILE:kse_simspark_standin> $<TARGET_FILE:kse_simspark_agent>)
set_tests_properties(simspark.TeamLauncherRunsThreeAgentsAgainstTheStandinProgram
  PROPERTIES TIMEOUT 60 LABELS e2e)

# tools/team.sh's start protocol with stub agents: the hold while an agent connects, the messages.
add_test(NAME simspark.TeamLauncherHoldsTheTeamWhileAnAgentConnectsAndNamesTheMissedStep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/team_launcher.sh)
set_tests_properties(simspark.TeamLauncherHoldsTheTeamWhileAnAgentConnectsAndNamesTheMissedStep
  PROPERTIES TIMEOUT 120 LABELS e2e)

# The generated behaviors (models/LogicalAgent, player_1, player_2 with the simspark profile), built
# by CMake from `kse build`'s output, play against the stand-in program: alone, and as a team.
add_test(NAME simspark.GeneratedAgentsBuildAndPlayAloneAndAsATeamAgainstTheStandin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generated_agents.sh
    $<TARGET_FILE:kse> $<TARGET_FILE:kse_simspark_standin> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/generated_agents "${KSE_SANITIZE}")
set_tests_properties(simspark.GeneratedAgentsBuildAndPlayAloneAndAsATeamAgainstTheStandin
  PROPERTIES TIMEOUT 400 COST 500 LABELS "e2e;sanitize")  # sanitize: also in the sanitizer build (docs/testing.md)
