# run_errors.cmake: replays every row of the recorded errors.txt that ends with an exit status
# (the original's crash on a missing value is checked separately: wumpsim must not crash).
#   -DPROGRAM=wumpsim -DERRORS=errors.txt -DWORKDIR=scratch folder
file(STRINGS "${ERRORS}" lines)
file(MAKE_DIRECTORY "${WORKDIR}")

# JSON string literal -> bytes (the recorded literals use only \n, \" and \\).
function(unquote literal out_var)
  string(REGEX REPLACE "^ *\"(.*)\" *$" "\\1" text "${literal}")
  string(REPLACE "\\\\" "\x01" text "${text}")
  string(REPLACE "\\n" "\n" text "${text}")
  string(REPLACE "\\\"" "\"" text "${text}")
  string(REPLACE "\x01" "\\" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

# The world files, from the "# World files used" section: `# name: "contents"`.
foreach(line IN LISTS lines)
  if(line MATCHES "^#? *([a-z]+\\.txt): (\".*\")$")
    unquote("${CMAKE_MATCH_2}" contents)
    file(WRITE "${WORKDIR}/${CMAKE_MATCH_1}" "${contents}")
  endif()
endforeach()
file(REMOVE "${WORKDIR}/nosuchfile.txt")
file(WRITE "${WORKDIR}/stdin.txt" "c\n")

set(checked 0)
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^wumpsim ")
    continue()
  endif()
  string(REPLACE " | " ";" fields "${line}")
  list(GET fields 0 command)
  list(GET fields 1 exit)
  list(GET fields 2 stdout_literal)
  list(GET fields 3 stderr_literal)
  if(NOT exit MATCHES "^[0-9]+$")
    continue()
  endif()
  unquote("${stdout_literal}" expected_out)
  unquote("${stderr_literal}" expected_err)
  separate_arguments(args UNIX_COMMAND "${command}")
  list(REMOVE_AT args 0)
  execute_process(COMMAND ${PROGRAM} ${args}
    WORKING_DIRECTORY "${WORKDIR}"
    INPUT_FILE "${WORKDIR}/stdin.txt"
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 30)
  if(NOT rc STREQUAL exit OR NOT out STREQUAL expected_out OR NOT err STREQUAL expected_err)
    message(FATAL_ERROR "`${command}`: exit ${rc} (expected ${exit})\n"
      "stdout [${out}]\nexpected [${expected_out}]\nstderr [${err}]")
  endif()
  math(EXPR checked "${checked} + 1")
endforeach()
if(checked LESS 9)
  message(FATAL_ERROR "only ${checked} rows of ${ERRORS} were checked")
endif()
message(STATUS "${checked} recorded error cases match")
