# kse_add_behavior keeps the user's code out of the build tree (cmake -P): a model with activity
# skeletons and the default OUTPUT_DIR (in the build tree) is refused with where the code goes, and
# nothing is written; with an OUTPUT_DIR in the source tree the skeletons are made there and an
# edit survives `rm -rf build`; a model whose activities are bound to code beside it still builds
# into the build tree.
#   -DKSE_DIR=kse build tree -DSOURCE=tests/emit/add_behavior -DWORK=dir -DMODELS=models -DGENERATOR=Ninja
cmake_minimum_required(VERSION 3.18)

function(configure expect_rc model)
  execute_process(
    COMMAND "${CMAKE_COMMAND}" -S "${WORK}/src" -B "${WORK}/src/build" -G "${GENERATOR}" "-Dkse_DIR=${KSE_DIR}"
            "-DKSE_TEST_MODEL=${model}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "configuring with ${model} ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}${err}")
  endif()
  string(REGEX REPLACE "[ \n]+" " " err "${err}")  # CMake wraps long message lines
  set(configure_err "${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(COPY "${SOURCE}/" DESTINATION "${WORK}/src")
file(COPY "${MODELS}/behavior" DESTINATION "${WORK}/src")

# 1. Skeletons would land in the build tree: refused, with the files and where they go instead.
configure(1 "${WORK}/src/behavior")
foreach(expected "is in the build tree, where `rm -rf build` would delete it"
                 "activities/behavior_Scan.cc" "activities: NAME: {call: \"ns::Function\"}"
                 "kse_add_behavior\\(bot behavior console \\\${CMAKE_CURRENT_SOURCE_DIR}/bot\\)")
  if(NOT configure_err MATCHES "${expected}")
    message(FATAL_ERROR "the refusal does not say '${expected}':\n${configure_err}")
  endif()
endforeach()
file(GLOB_RECURSE written "${WORK}/src/build/bot/*")
if(written)
  message(FATAL_ERROR "a refused kse_add_behavior wrote into the build tree: ${written}")
endif()

# 2. OUTPUT_DIR in the source tree: the skeletons are made there, and survive `rm -rf build`.
file(REMOVE_RECURSE "${WORK}/src/build")
configure(0 "${WORK}/src/behavior" "-DKSE_TEST_OUTPUT_DIR=${WORK}/src/bot")
set(skeleton "${WORK}/src/bot/activities/behavior_Scan.cc")
if(NOT EXISTS "${skeleton}")
  message(FATAL_ERROR "no skeleton ${skeleton}")
endif()
file(APPEND "${skeleton}" "// the user's code\n")
file(READ "${skeleton}" edited)
file(REMOVE_RECURSE "${WORK}/src/build")
configure(0 "${WORK}/src/behavior" "-DKSE_TEST_OUTPUT_DIR=${WORK}/src/bot")
file(READ "${skeleton}" after)
if(NOT after STREQUAL edited)
  message(FATAL_ERROR "the user's ${skeleton} did not survive rm -rf build")
endif()

# 3. A model whose activities are all bound to code beside the model needs no file of the user's in
#    OUT: the build tree is fine, and the project builds with that code compiled in.
file(REMOVE_RECURSE "${WORK}/src/build")
configure(0 "${WORK}/src/bound" "-DKSE_TEST_OUTPUT_DIR=")
if(NOT EXISTS "${WORK}/src/build/bot/CMakeLists.txt" OR EXISTS "${WORK}/src/build/bot/activities")
  message(FATAL_ERROR "kse_add_behavior did not generate the bound model into the build tree, without skeletons")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK}/src/build" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the bound model's project does not build:\n${out}${err}")
endif()
message(STATUS "kse_add_behavior: skeletons refused in the build tree, kept across rm -rf build in the source tree, "
               "a fully bound model built from the build tree")
