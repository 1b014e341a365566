# Tests of the Wumpus World framework: the rules, world files, options, the recorded transcripts
# of the original simulator (byte for byte), the glibc seed worlds, and the hunter's knowledge.
set(recorded ${CMAKE_CURRENT_SOURCE_DIR}/recorded)
set(plans ${CMAKE_CURRENT_SOURCE_DIR}/plans)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${scratch})

# wumpsim on each recorded transcript: "name|arguments" (arguments joined by |).
set(transcripts
  "sample-win|-world|testworld.txt"
  "sample-pit|-world|testworld.txt"
  "sample-climb|-world|testworld.txt"
  "tries-2|-world|testworld.txt|-tries|2"
  "trials-2-tries-3|-world|testworld.txt|-trials|2|-tries|3"
  "sample-shoot-bump|-world|testworld.txt"
  "float32-average|-world|testworld.txt|-trials|13"
  "huh-then-climb|-world|testworld.txt"
  "seed-1-climb|-seed|1")
foreach(entry ${transcripts})
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(REMOVE_AT parts 0)
  string(REPLACE ";" "|" args "${parts}")
  add_test(NAME wumpus.transcript.${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:wumpsim> "-DARGS=${args}"
      -DWORKDIR=${recorded} -DINPUT=${plans}/${name}.keys -DEXPECTED=${recorded}/${name}.txt
      -DACTUAL=${scratch}/${name}.out -P ${CMAKE_CURRENT_SOURCE_DIR}/run_transcript.cmake)
  set_tests_properties(wumpus.transcript.${name} PROPERTIES LABELS golden)
endforeach()

# The 1000-move limit: 1000 x TURNLEFT; the recorded README gives the transcript's sha256.
add_test(NAME wumpus.transcript.move-limit-1000-turnlefts
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:wumpsim> "-DARGS=-world|testworld.txt"
    -DWORKDIR=${recorded} -DREPEAT_KEY=l -DREPEAT_COUNT=1000
    -DEXPECTED_SHA256=2f439c8cc36a8eedb7dd9ac8a04f45ad245e789d7dbd09b660c28c8227ad2dbb
    -DACTUAL=${scratch}/move-limit.out -P ${CMAKE_CURRENT_SOURCE_DIR}/run_transcript.cmake)
set_tests_properties(wumpus.transcript.move-limit-1000-turnlefts PROPERTIES LABELS golden)

# Every recorded error path (unknown option, world-file errors, zero trials).
add_test(NAME wumpus.recorded_errors_match
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:wumpsim> -DERRORS=${recorded}/errors.txt
    -DWORKDIR=${scratch}/errors -P ${CMAKE_CURRENT_SOURCE_DIR}/run_errors.cmake)
set_tests_properties(wumpus.recorded_errors_match PROPERTIES LABELS golden)

# Where the original crashes (atoi(NULL)) wumpsim prints a message and exits 1.
foreach(option size trials tries seed world)
  add_test(NAME wumpus.missing_value_of_${option}_is_an_error
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:wumpsim> -DARGS=-${option}
      -DWORKDIR=${recorded} -DINPUT=${plans}/sample-climb.keys
      -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/expected/missing-value-${option}.txt -DEXPECTED_EXIT=1
      -DACTUAL=${scratch}/missing-${option}.out -P ${CMAKE_CURRENT_SOURCE_DIR}/run_transcript.cmake)
  set_tests_properties(wumpus.missing_value_of_${option}_is_an_error PROPERTIES LABELS golden)
endforeach()

# End of input ends the run cleanly (the original loops forever).
add_test(NAME wumpus.keyboard_end_of_input_ends_the_run
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:wumpsim> "-DARGS=-world|testworld.txt|-tries|3"
    -DWORKDIR=${recorded} -DINPUT=${plans}/end-of-input.keys
    -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/expected/end-of-input.txt
    -DACTUAL=${scratch}/end-of-input.out -P ${CMAKE_CURRENT_SOURCE_DIR}/run_transcript.cmake)
set_tests_properties(wumpus.keyboard_end_of_input_ends_the_run PROPERTIES LABELS golden)

add_executable(wumpus_tests
  world_rules_test.cc
  world_file_test.cc
  simulator_test.cc
  seed_worlds_test.cc)
target_link_libraries(wumpus_tests PRIVATE wumpus_world GTest::gtest_main
  $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(wumpus_tests PRIVATE WUMPUS_RECORDED="${recorded}")
gtest_discover_tests(wumpus_tests TEST_PREFIX wumpus. PROPERTIES TIMEOUT 60 LABELS unit)

# The hunter's knowledge (models/hunter user code: percepts, inference, planning, risks); the
# hunter itself, its statechart deciding, plays in tests/e2e_wumpus.
set(hunter_dir ${PROJECT_SOURCE_DIR}/models/hunter)
add_library(hunter_knowledge STATIC ${hunter_dir}/hunter_knowledge.cc ${hunter_dir}/hunter_inference.cc
  ${hunter_dir}/hunter_planning.cc ${hunter_dir}/hunter_risk.cc)
target_include_directories(hunter_knowledge PUBLIC ${hunter_dir})
target_link_libraries(hunter_knowledge PUBLIC wumpus_world PRIVATE $<BUILD_INTERFACE:kse_warnings>)

add_executable(hunter_knowledge_tests hunter_knowledge_test.cc)
target_link_libraries(hunter_knowledge_tests PRIVATE hunter_knowledge GTest::gtest_main
  $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(hunter_knowledge_tests TEST_PREFIX wumpus. PROPERTIES TIMEOUT 120 LABELS unit)

# The framework used from a copied location by a separate project (as a generated one will be).
add_test(NAME wumpus.framework_builds_standalone_from_a_copy
  COMMAND ${CMAKE_COMMAND} -DFRAMEWORK=${CMAKE_CURRENT_SOURCE_DIR}/.. -DWORK=${scratch}/standalone
    "-DGENERATOR=${CMAKE_GENERATOR}" -DRECORDED=${recorded} -DPLAN=${plans}/sample-win.keys
    -P ${CMAKE_CURRENT_SOURCE_DIR}/standalone_build.cmake)
set_tests_properties(wumpus.framework_builds_standalone_from_a_copy PROPERTIES TIMEOUT 300 LABELS e2e)
