# Compile-and-run test driver (cmake -P): kse build MODEL -> OUT, build OUT with -Werror, check the
# generated sources with clang too, prove an edited skeleton survives a rebuild, then run the console
# host on SCENARIO and compare its output with EXPECTED (KSE_UPDATE_GOLDENS=1 rewrites EXPECTED).
cmake_minimum_required(VERSION 3.18)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${OUT}")
run("${KSE}" build --framework "${FRAMEWORK}" -o "${OUT}" "${MODEL}")

# An edited skeleton survives a rebuild (the original's guarantee).
file(GLOB skeletons "${OUT}/activities/*.cc")
list(SORT skeletons)
if(skeletons)
  list(GET skeletons 0 edited)
  file(APPEND "${edited}" "// edited by the test\n")
  run("${KSE}" build --framework "${FRAMEWORK}" -o "${OUT}" "${MODEL}")
  file(READ "${edited}" text)
  if(NOT text MATCHES "// edited by the test")
    message(FATAL_ERROR "kse build overwrote the edited skeleton ${edited}")
  endif()
endif()

run("${CMAKE_COMMAND}" -S "${OUT}" -B "${OUT}/build" -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX}"
    "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror")
run("${CMAKE_COMMAND}" --build "${OUT}/build")

# Regenerating unchanged code keeps the files (and their mtimes): the next build has nothing to do.
if(GENERATOR STREQUAL "Ninja")
  run("${KSE}" build --framework "${FRAMEWORK}" -o "${OUT}" "${MODEL}")
  if(NOT run_output MATCHES "\\(([0-9]+) files written, ([0-9]+) of them unchanged" OR
     NOT CMAKE_MATCH_1 EQUAL CMAKE_MATCH_2)
    message(FATAL_ERROR "kse build rewrote unchanged files: ${run_output}")
  endif()
  run("${CMAKE_COMMAND}" --build "${OUT}/build")
  if(NOT run_output MATCHES "no work to do")
    message(FATAL_ERROR "rebuilding after an unchanged kse build did work:\n${run_output}")
  endif()
endif()

if(CLANGXX)
  file(GLOB_RECURSE sources "${OUT}/*.cc")
  list(FILTER sources EXCLUDE REGEX "/build/")
  set(includes -I "${OUT}" -I "${RUNTIME_INCLUDE}" -I "${MODEL}")
  foreach(dir ${EXTRA_INCLUDES})
    list(APPEND includes -I "${dir}")
  endforeach()
  foreach(source ${sources})
    run("${CLANGXX}" -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror ${includes} "${source}")
  endforeach()
endif()

find_program(host NAMES console PATHS "${OUT}/build" NO_DEFAULT_PATH)
if(NOT host)
  message(FATAL_ERROR "the console host was not built in ${OUT}/build")
endif()
run("${host}" "${SCENARIO}")
if("$ENV{KSE_UPDATE_GOLDENS}" STREQUAL "1")
  file(WRITE "${EXPECTED}" "${run_output}")
  return()
endif()
file(READ "${EXPECTED}" expected)
if(NOT run_output STREQUAL expected)
  message(FATAL_ERROR "the console trace differs from ${EXPECTED}\n--- expected\n${expected}--- got\n${run_output}")
endif()
message(STATUS "trace matches ${EXPECTED}")
