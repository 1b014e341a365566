# standalone_build.cmake: copies the framework (without its tests) elsewhere, builds a separate
# project that uses it through wumpus.cmake with its own Agent, and replays the sample win.
#   -DFRAMEWORK=frameworks/wumpus -DWORK=scratch dir -DGENERATOR=Ninja -DRECORDED=recorded dir
file(REMOVE_RECURSE "${WORK}")
file(COPY "${FRAMEWORK}/src" "${FRAMEWORK}/keyboard" "${FRAMEWORK}/wumpus.cmake"
  DESTINATION "${WORK}/copied/wumpus")
file(COPY "${FRAMEWORK}/keyboard/Agent.h" "${FRAMEWORK}/keyboard/Agent.cc"
  DESTINATION "${WORK}/project/agent")
file(WRITE "${WORK}/project/CMakeLists.txt" [=[
cmake_minimum_required(VERSION 3.18)
project(standalone_agent CXX)
include(${CMAKE_CURRENT_SOURCE_DIR}/../copied/wumpus/wumpus.cmake)
wumpus_add_simulator(wumpsim agent/Agent.cc)
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -S "${WORK}/project" -B "${WORK}/build" -G "${GENERATOR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure failed:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/build"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "build failed:\n${out}")
endif()
execute_process(COMMAND "${WORK}/build/wumpsim" -world testworld.txt
  WORKING_DIRECTORY "${RECORDED}" INPUT_FILE "${PLAN}"
  OUTPUT_VARIABLE out RESULT_VARIABLE rc TIMEOUT 30)
file(READ "${RECORDED}/sample-win.txt" expected)
if(NOT rc EQUAL 0 OR NOT out STREQUAL expected)
  message(FATAL_ERROR "the standalone wumpsim (exit ${rc}) does not replay sample-win.txt:\n${out}")
endif()
