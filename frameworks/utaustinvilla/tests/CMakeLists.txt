# utaustinvilla tests: each bundled model the profile builds is generated (deterministically), compared
# with tests/golden/utaustinvilla/<model> and compiled against the base-code header stand-in.
set_property(DIRECTORY APPEND PROPERTY LABELS e2e)  # every test here (docs/testing.md)
foreach(model LogicalAgent player_1 player_2 villa_kicker)
  set(test utaustinvilla.${model}_MatchesItsGoldenFilesAndCompilesAgainstTheBaseCodeHeaders)
  add_test(NAME ${test}
    COMMAND ${CMAKE_COMMAND}
      -DKSE=$<TARGET_FILE:kse> -DMODEL=${PROJECT_SOURCE_DIR}/models/${model} -DNAME=${model}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/${model}
      -DGOLDEN=${PROJECT_SOURCE_DIR}/tests/golden/utaustinvilla/${model}
      -DCXX=${CMAKE_CXX_COMPILER} -DSTANDIN=${CMAKE_CURRENT_SOURCE_DIR}/base_standin
      -DFRAMEWORK_INCLUDE=${CMAKE_CURRENT_SOURCE_DIR}/../include
      -DRUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
      -P ${CMAKE_CURRENT_SOURCE_DIR}/generated_code_test.cmake)
  set_tests_properties(${test} PROPERTIES TIMEOUT 120)
endforeach()
