# Every golden of one framework compiles with clang++ -Wall -Wextra -Wpedantic -Werror (cmake -P).
# FRAMEWORK, SOURCE_DIR, CLANGXX, EXTRA_INCLUDES (headers a framework's tests stand in with). Each tests/golden/FRAMEWORK/MODEL/*.cc (activities too) is checked
# with -fsyntax-only against the runtime, the model folder (user headers) and the bundled framework
# headers: the `build: include_dirs: [...]` of frameworks/FRAMEWORK/profile.yaml and, for a console
# golden, of the framework the model declares (a mock keeping real types needs them).
cmake_minimum_required(VERSION 3.18)

function(framework_includes framework out)
  set(dirs)
  set(profile "${SOURCE_DIR}/frameworks/${framework}/profile.yaml")
  if(EXISTS "${profile}")
    file(READ "${profile}" text)
    if(text MATCHES "\n  include_dirs: \\[([^]]*)\\]")
      string(REPLACE "," ";" items "${CMAKE_MATCH_1}")
      foreach(item ${items})
        string(STRIP "${item}" item)
        list(APPEND dirs -I "${SOURCE_DIR}/frameworks/${framework}/${item}")
      endforeach()
    endif()
  endif()
  set(${out} ${dirs} PARENT_SCOPE)
endfunction()

file(GLOB models LIST_DIRECTORIES true "${SOURCE_DIR}/tests/golden/${FRAMEWORK}/*")
set(checked 0)
foreach(golden ${models})
  get_filename_component(model "${golden}" NAME)
  framework_includes("${FRAMEWORK}" includes)
  set(yaml "${SOURCE_DIR}/models/${model}/${model}.kse.yaml")
  if(FRAMEWORK STREQUAL "console" AND EXISTS "${yaml}")
    file(STRINGS "${yaml}" declared REGEX "^framework: *[A-Za-z0-9_]+")
    if(declared MATCHES "framework: *([A-Za-z0-9_]+)")
      framework_includes("${CMAKE_MATCH_1}" more)
      list(APPEND includes ${more})
    endif()
  endif()
  foreach(dir ${EXTRA_INCLUDES})
    list(APPEND includes -I "${dir}")
  endforeach()
  file(GLOB_RECURSE sources "${golden}/*.cc")
  list(SORT sources)
  if(NOT sources)
    continue()
  endif()
  # One clang run per golden (several files, one -fsyntax-only each).
  execute_process(
    COMMAND "${CLANGXX}" -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
            -I "${golden}" -I "${SOURCE_DIR}/runtime/include" -I "${SOURCE_DIR}/models/${model}" ${includes} ${sources}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "clang++ -Werror fails on ${golden}:\n${out}${err}")
  endif()
  list(LENGTH sources n)
  math(EXPR checked "${checked} + ${n}")
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "no golden source found under tests/golden/${FRAMEWORK}")
endif()
message(STATUS "${checked} generated sources of ${FRAMEWORK} compile with clang++ -Werror")
