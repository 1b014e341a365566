# Emitter tests: printer, namer, the C++ emitter on hand-built charts, goldens, determinism, kse build.
add_executable(emit_unit_test printer_test.cc namer_test.cc cpp_emitter_test.cc cpp_model_types_test.cc)
target_link_libraries(emit_unit_test PRIVATE kse_emit kse_transform kse_model GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(emit_unit_test PROPERTIES LABELS unit)


# Goldens (tests/golden/<framework>/<model>/, KSE_UPDATE_GOLDENS=1 rewrites), determinism, output writer.
add_executable(emit_golden_test golden_test.cc output_writer_test.cc)
target_link_libraries(emit_golden_test PRIVATE kse_cli GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(emit_golden_test PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   KSE_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(emit_golden_test PROPERTIES LABELS golden)

# Compile-and-run: kse build -> the generated CMake project (-Wall -Wextra -Werror; clang syntax check)
# -> the console host on a scenario, compared with the expected trace. Kept few: each builds a project.
find_program(KSE_CLANGXX clang++)
# Every bundled model: one written for another framework runs with that framework mocked
# (docs/profiles.md "Mocked frameworks"); the hunter's own C++ needs the wumpus headers.
file(GLOB model_dirs LIST_DIRECTORIES true "${PROJECT_SOURCE_DIR}/models/*")
set(KSE_CONSOLE_EXTRA_INCLUDES_hunter "${PROJECT_SOURCE_DIR}/frameworks/wumpus/src")
foreach(model_dir ${model_dirs})
  if(NOT IS_DIRECTORY "${model_dir}")
    continue()
  endif()
  get_filename_component(model "${model_dir}" NAME)
  add_test(NAME CppBuild.${model}_RunsItsScenarioOnTheConsoleHost
    COMMAND ${CMAKE_COMMAND}
      -DKSE=$<TARGET_FILE:kse> -DMODEL=${PROJECT_SOURCE_DIR}/models/${model} -DFRAMEWORK=console
      "-DEXTRA_INCLUDES=${KSE_CONSOLE_EXTRA_INCLUDES_${model}}"
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/run/${model}
      -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${model}.scenario
      -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/scenarios/${model}.expected
      -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER} -DCLANGXX=${KSE_CLANGXX}
      -DRUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_generated.cmake)
  set_tests_properties(CppBuild.${model}_RunsItsScenarioOnTheConsoleHost PROPERTIES TIMEOUT 300 LABELS e2e)
endforeach()

# Every golden's generated sources compile with clang -Werror against the bundled framework headers
# (g++ -Werror builds them in the compile-and-run tests above and in each framework's tests).
if(KSE_CLANGXX)
  # The UT Austin Villa base code is not bundled: its tests' stand-in headers replace it.
  set(KSE_GOLDEN_EXTRA_INCLUDES_utaustinvilla "${PROJECT_SOURCE_DIR}/frameworks/utaustinvilla/tests/base_standin")
  file(GLOB golden_frameworks LIST_DIRECTORIES true "${PROJECT_SOURCE_DIR}/tests/golden/*")
  foreach(dir ${golden_frameworks})
    get_filename_component(framework "${dir}" NAME)
    add_test(NAME CppGolden.${framework}_CompilesWithClangWerror
      COMMAND ${CMAKE_COMMAND} -DFRAMEWORK=${framework} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANGXX=${KSE_CLANGXX}
        "-DEXTRA_INCLUDES=${KSE_GOLDEN_EXTRA_INCLUDES_${framework}}" -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_clang.cmake)
    set_tests_properties(CppGolden.${framework}_CompilesWithClangWerror PROPERTIES TIMEOUT 300 LABELS e2e)
  endforeach()
endif()

# The consumer project: cmake --install into a prefix in the build tree, then find_package(kse) and
# kse_add_behavior() in a project of its own, which must regenerate when the model changes.
add_test(NAME CppBuild.ConsumerProjectBuildsAgainstTheInstalledPackage
  COMMAND ${CMAKE_COMMAND}
    -DKSE_BUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DMODEL=${PROJECT_SOURCE_DIR}/models/wumpie
    -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(CppBuild.ConsumerProjectBuildsAgainstTheInstalledPackage PROPERTIES TIMEOUT 300 LABELS e2e)

# kse_add_behavior() keeps user-owned skeletons out of the build tree (refused there, with where the
# code goes), and an OUTPUT_DIR in the source tree keeps them across `rm -rf build`.
add_test(NAME CppBuild.AddBehaviorKeepsTheUsersCodeOutOfTheBuildTree
  COMMAND ${CMAKE_COMMAND}
    -DKSE_DIR=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/add_behavior
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/add_behavior -DMODELS=${PROJECT_SOURCE_DIR}/models -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/add_behavior_test.cmake)
set_tests_properties(CppBuild.AddBehaviorKeepsTheUsersCodeOutOfTheBuildTree PROPERTIES TIMEOUT 300 LABELS e2e)

# Messages P(sender, receiver, content) end to end: two generated behaviors in one process talk
# through a MessageHub (tests/emit/messages: ping and pong, and the driver that hosts both).
add_test(NAME CppBuild.TwoBehaviorsExchangeMessagesThroughAMessageHub
  COMMAND ${CMAKE_COMMAND}
    -DKSE=$<TARGET_FILE:kse> -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/messages -DWORK=${CMAKE_CURRENT_BINARY_DIR}/messages
    -DKSE_DIR=${PROJECT_BINARY_DIR} -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/messages_test.cmake)
set_tests_properties(CppBuild.TwoBehaviorsExchangeMessagesThroughAMessageHub PROPERTIES TIMEOUT 300 LABELS e2e)
