# End to end on the Wumpus World: each behavior goes through `kse build --framework wumpus` and the
# generated CMake project (one configure and build each, a fixture), then its wumpsim plays.
# Labelled `sanitize` too: they also run in the sanitizer build (docs/testing.md).
set(e2e_src ${CMAKE_CURRENT_SOURCE_DIR})
set(e2e_out ${CMAKE_CURRENT_BINARY_DIR})
set(sample_dir ${PROJECT_SOURCE_DIR}/frameworks/wumpus/tests/recorded)  # testworld.txt: the sample world of docs/wumpus-rules.md

# The generated code and the user activities are built as the rest of kse: with its sanitizers
# (kse::runtime brings the link flags) and with warnings as errors under KSE_WERROR.
set(e2e_flags "-Wall -Wextra")
if(KSE_WERROR)
  string(APPEND e2e_flags " -Werror")
endif()
if(KSE_SANITIZE)
  string(APPEND e2e_flags " -fsanitize=${KSE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all")
endif()

string(TOUPPER "${CMAKE_BUILD_TYPE}" _kse_config)  # built with kse's flags of that type too
foreach(model hunter wumpie)
  add_test(NAME e2e_wumpus.${model}_builds_through_kse_build_and_generated_cmake
    COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DMODEL=${PROJECT_SOURCE_DIR}/models/${model}
      -DOUT=${e2e_out}/${model}_wumpus -DKSE_DIR=${PROJECT_BINARY_DIR} "-DGENERATOR=${CMAKE_GENERATOR}"
      -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCXX_FLAGS=${e2e_flags}"
      "-DCONFIG_FLAGS=${CMAKE_CXX_FLAGS_${_kse_config}}"
      -P ${e2e_src}/build_behavior.cmake)
  set_tests_properties(e2e_wumpus.${model}_builds_through_kse_build_and_generated_cmake PROPERTIES
    FIXTURES_SETUP e2e_wumpus_${model} TIMEOUT 600 LABELS "e2e;sanitize")
endforeach()

# The reactive wumpie (percept guards, position kept by the actions) takes the gold in 5 moves and
# walks home in 9: measured 986 (14 moves), deterministic on the sample world.
add_test(NAME e2e_wumpus.wumpie_wins_the_sample_world_with_986
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${e2e_out}/wumpie_wumpus/build/wumpsim "-DARGS=-world|testworld.txt"
    -DWORKDIR=${sample_dir} -DMIN_AVERAGE=986 -DMIN_WINS=1 -DMAX_DEATHS=0 -P ${e2e_src}/play.cmake)
set_tests_properties(e2e_wumpus.wumpie_wins_the_sample_world_with_986 PROPERTIES
  FIXTURES_REQUIRED e2e_wumpus_wumpie TIMEOUT 120 LABELS "e2e;sanitize")

# The sample world's gold is reachable over provably safe squares: the hunter must win it.
add_test(NAME e2e_wumpus.hunter_wins_the_sample_world
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${e2e_out}/hunter_wumpus/build/wumpsim "-DARGS=-world|testworld.txt"
    -DWORKDIR=${sample_dir} -DMIN_WINS=1 -DMAX_DEATHS=0 -P ${e2e_src}/play.cmake)
# The floors are set a little below the measurement of the hunter whose takeRisk branch steps onto
# unproven squares by their expected score (docs/frameworks/wumpus.md): 324.892 with 350 wins and 11
# deaths on the glibc -seed 1 worlds, 337.617 with 3647 wins and 130 deaths on 10 000 -seed 7 worlds.
# The safe hunter before it (318.379 and 332.81, no death) is below both average floors.
add_test(NAME e2e_wumpus.hunter_1000_seed1_worlds_average_above_floor
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${e2e_out}/hunter_wumpus/build/wumpsim "-DARGS=-trials|1000|-seed|1"
    -DWORKDIR=${e2e_out} -DMIN_AVERAGE=320 -DMIN_WINS=340 -DMAX_DEATHS=15 -P ${e2e_src}/play.cmake)
add_test(NAME e2e_wumpus.hunter_10000_seed7_worlds_average_above_floor
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${e2e_out}/hunter_wumpus/build/wumpsim "-DARGS=-trials|10000|-seed|7"
    -DWORKDIR=${e2e_out} -DMIN_AVERAGE=335 -DMIN_WINS=3600 -DMAX_DEATHS=150 -P ${e2e_src}/play.cmake)
set_tests_properties(e2e_wumpus.hunter_wins_the_sample_world
  e2e_wumpus.hunter_1000_seed1_worlds_average_above_floor
  e2e_wumpus.hunter_10000_seed7_worlds_average_above_floor PROPERTIES
  FIXTURES_REQUIRED e2e_wumpus_hunter TIMEOUT 300 LABELS e2e)
# The 1000 worlds also under ASan/UBSan (the generated hunter and its knowledge); 10 000 in release only.
set_tests_properties(e2e_wumpus.hunter_1000_seed1_worlds_average_above_floor PROPERTIES LABELS "e2e;sanitize")
