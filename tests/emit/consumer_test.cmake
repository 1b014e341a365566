# Consumer-project test driver (cmake -P): install kse into WORK/prefix, build the consumer project
# against it, run it, then change the model's annotations and check that the next build regenerates.
cmake_minimum_required(VERSION 3.18)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
run("${CMAKE_COMMAND}" --install "${KSE_BUILD_DIR}" --prefix "${WORK}/prefix")
foreach(f bin/kse lib/cmake/kse/kseConfig.cmake lib/cmake/kse/kseTargets.cmake include/kse/runtime/machine.h
          share/kse/frameworks/console/profile.yaml)
  if(NOT EXISTS "${WORK}/prefix/${f}")
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()

# A copy of the model, so the test can edit it.
file(COPY "${MODEL}/" DESTINATION "${WORK}/model")
run("${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE}" -B "${WORK}/build" -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX}"
    "-DCMAKE_PREFIX_PATH=${WORK}/prefix" "-DKSE_TEST_MODEL=${WORK}/model" "-DKSE_TEST_OUTPUT_DIR=${WORK}/wumpie_bot"
    "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Werror")
run("${CMAKE_COMMAND}" --build "${WORK}/build")
run("${WORK}/build/consumer")
if(NOT run_output MATCHES "initial posY=1\n")
  message(FATAL_ERROR "unexpected consumer output:\n${run_output}")
endif()

# Edit the model: the next build must regenerate (configure dependency), with no other command.
file(GLOB annotations "${WORK}/model/*.kse.yaml")
file(READ "${annotations}" text)
string(REGEX REPLACE "posY: {type: int, init: 1" "posY: {type: int, init: 7" edited "${text}")
if(edited STREQUAL text)
  message(FATAL_ERROR "the test could not edit posY's init in ${annotations}")
endif()
file(WRITE "${annotations}" "${edited}")
run("${CMAKE_COMMAND}" --build "${WORK}/build")
run("${WORK}/build/consumer")
if(NOT run_output MATCHES "initial posY=7\n")
  message(FATAL_ERROR "the behavior was not regenerated after the model changed:\n${run_output}")
endif()
message(STATUS "consumer project built against ${WORK}/prefix and regenerated after a model edit")
