# run_transcript.cmake: runs wumpsim with a plan on stdin and compares stdout byte for byte.
#   -DPROGRAM=wumpsim -DARGS="-world|testworld.txt" -DWORKDIR=dir -DINPUT=plan
#   -DEXPECTED=transcript [-DEXPECTED_SHA256=hex] [-DEXPECTED_EXIT=0] [-DACTUAL=file]
# Without INPUT, a plan of REPEAT_COUNT lines of REPEAT_KEY is written to ACTUAL.keys.
string(REPLACE "|" ";" args "${ARGS}")
if(NOT DEFINED EXPECTED_EXIT)
  set(EXPECTED_EXIT 0)
endif()
if(NOT DEFINED INPUT)
  string(REPEAT "${REPEAT_KEY}\n" ${REPEAT_COUNT} plan)
  set(INPUT "${ACTUAL}.keys")
  file(WRITE "${INPUT}" "${plan}")
endif()
execute_process(COMMAND ${PROGRAM} ${args}
  WORKING_DIRECTORY ${WORKDIR}
  INPUT_FILE ${INPUT}
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  RESULT_VARIABLE rc
  TIMEOUT 30)
file(WRITE "${ACTUAL}" "${out}")
if(NOT rc STREQUAL "${EXPECTED_EXIT}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXPECTED_EXIT}; stderr: ${err}")
endif()
if(NOT err STREQUAL "")
  message(FATAL_ERROR "unexpected stderr: ${err}")
endif()
if(DEFINED EXPECTED_SHA256)
  file(SHA256 "${ACTUAL}" sha)
  if(NOT sha STREQUAL EXPECTED_SHA256)
    file(SIZE "${ACTUAL}" size)
    message(FATAL_ERROR
      "stdout (${ACTUAL}, ${size} bytes) has sha256 ${sha}, expected ${EXPECTED_SHA256}")
  endif()
else()
  file(READ "${EXPECTED}" expected)
  if(NOT out STREQUAL expected)
    execute_process(COMMAND diff -u "${EXPECTED}" "${ACTUAL}" OUTPUT_VARIABLE diff)
    message(FATAL_ERROR "stdout differs from ${EXPECTED}:\n${diff}")
  endif()
endif()
