# The utaustinvilla test driver (cmake -P): kse build MODEL twice (same bytes), compare with the golden
# files tests/golden/utaustinvilla/NAME (KSE_UPDATE_GOLDENS=1 rewrites them), then compile every
# generated source, and a main.cc-like registration, with g++ -fsyntax-only against the base-code header
# stand-in. Inputs: KSE MODEL NAME OUT GOLDEN CXX STANDIN FRAMEWORK_INCLUDE RUNTIME_INCLUDE.
cmake_minimum_required(VERSION 3.18)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}${err}")
  endif()
endfunction()

# The files the generator owns; kse_location.cmake and .kse-manifest name this machine and are not goldens.
function(generated_files dir out_var)
  file(GLOB_RECURSE files RELATIVE "${dir}" "${dir}/*")
  list(FILTER files EXCLUDE REGEX "^(kse_location\\.cmake|\\.kse-manifest|build/.*)$")
  list(SORT files)
  set(${out_var} "${files}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${OUT}")
run("${KSE}" build --framework utaustinvilla -o "${OUT}/first" "${MODEL}")
run("${KSE}" build --framework utaustinvilla -o "${OUT}/second" "${MODEL}")
generated_files("${OUT}/first" files)
generated_files("${OUT}/second" second_files)
if(NOT files STREQUAL second_files)
  message(FATAL_ERROR "two runs generated different files:\n${files}\n${second_files}")
endif()
foreach(f ${files})
  file(READ "${OUT}/first/${f}" a)
  file(READ "${OUT}/second/${f}" b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "two runs generated different bytes in ${f}")
  endif()
endforeach()
if(files MATCHES "(^|;)activities/")
  message(FATAL_ERROR "the profile leaves activities to the user (skeletons): ${files}")
endif()

if("$ENV{KSE_UPDATE_GOLDENS}" STREQUAL "1")
  file(REMOVE_RECURSE "${GOLDEN}")
  foreach(f ${files})
    configure_file("${OUT}/first/${f}" "${GOLDEN}/${f}" COPYONLY)
  endforeach()
  message(STATUS "rewrote ${GOLDEN}")
else()
  if(NOT IS_DIRECTORY "${GOLDEN}")
    message(FATAL_ERROR "${GOLDEN} is missing; run tools/update_goldens")
  endif()
  generated_files("${GOLDEN}" golden_files)
  if(NOT files STREQUAL golden_files)
    message(FATAL_ERROR "generated files differ from the golden ones (tools/update_goldens refreshes them):\n"
                        "generated: ${files}\ngolden:    ${golden_files}")
  endif()
  foreach(f ${files})
    execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${GOLDEN}/${f}" "${OUT}/first/${f}" RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      execute_process(COMMAND diff -u "${GOLDEN}/${f}" "${OUT}/first/${f}" OUTPUT_VARIABLE diff)
      message(FATAL_ERROR "${f} differs from its golden file (tools/update_goldens refreshes it):\n${diff}")
    endif()
  endforeach()
endif()

# What main.cc adds: the include and the one branch of its behavior selection.
file(WRITE "${OUT}/registration.cc"
  "#include \"behaviors/naobehavior.h\"\n"
  "#include \"villa_agent.h\"\n"
  "Behavior* Select(const std::string& agentType, const std::string& teamName, int uNum,\n"
  "                 const std::map<std::string, std::string>& namedParams, const std::string& rsg) {\n"
  "  Behavior* behavior = nullptr;\n"
  "  if (agentType == \"${NAME}\") {\n"
  "    behavior = ${NAME}::NewVillaBehavior(teamName, uNum, namedParams, rsg);\n"
  "  }\n"
  "  return behavior;\n"
  "}\n")
file(GLOB sources "${OUT}/first/*.cc")
list(SORT sources)
foreach(source ${sources} "${OUT}/registration.cc")
  run("${CXX}" -std=gnu++17 -fsyntax-only -Wall -Wextra -Wpedantic -Wshadow -Werror
      -I "${OUT}/first" -I "${STANDIN}" -I "${FRAMEWORK_INCLUDE}" -I "${RUNTIME_INCLUDE}" "${source}")
endforeach()
list(LENGTH sources n)
message(STATUS "${NAME}: golden files match; ${n} generated sources and the registration compile against the stand-in")
