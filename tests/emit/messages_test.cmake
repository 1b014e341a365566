# Messages end to end (cmake -P): kse build ping and pong (console profile), build both into one
# program with the driver project (-Wall -Wextra -Werror), run it; it exits 0 only if every
# message was matched by sender, receiver and content as the models say.
#   -DKSE=kse -DSOURCE=tests/emit/messages -DWORK=dir -DKSE_DIR=kse build tree -DGENERATOR=Ninja -DCXX=c++
cmake_minimum_required(VERSION 3.18)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

foreach(model ping pong)
  run("${KSE}" build --framework console -o "${WORK}/${model}" "${SOURCE}/${model}")
endforeach()
run("${CMAKE_COMMAND}" -S "${SOURCE}/driver" -B "${WORK}/build" -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX}"
    "-Dkse_DIR=${KSE_DIR}" "-DPING_DIR=${WORK}/ping" "-DPONG_DIR=${WORK}/pong"
    "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror")
run("${CMAKE_COMMAND}" --build "${WORK}/build")
run("${WORK}/build/messages")
message(STATUS "${run_output}")
