# same_games.cmake: two wumpsim programs must print the same text for the same options (here: the
# generated hunter statechart against the agent that plays HunterKnowledge::Decide() alone).
#   -DEXPECTED=wumpsim_hunter -DACTUAL=generated wumpsim -DARGS="-trials|300|-seed|5|-tries|3"
string(REPLACE "|" ";" args "${ARGS}")
foreach(which EXPECTED ACTUAL)
  execute_process(COMMAND "${${which}}" ${args} OUTPUT_VARIABLE ${which}_out ERROR_VARIABLE err
    RESULT_VARIABLE rc TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${which}} exited with ${rc}: ${err}")
  endif()
endforeach()
if(NOT EXPECTED_out STREQUAL ACTUAL_out)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/same_games_expected.txt" "${EXPECTED_out}")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/same_games_actual.txt" "${ACTUAL_out}")
  message(FATAL_ERROR "the games differ: compare same_games_expected.txt and same_games_actual.txt in "
    "${CMAKE_CURRENT_BINARY_DIR}")
endif()
string(LENGTH "${ACTUAL_out}" length)
message(STATUS "identical transcripts (${length} characters)")
