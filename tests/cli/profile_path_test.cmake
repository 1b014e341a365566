# `kse check`/`kse build --profile-path DIR`: the pipeline's type checks read the profile from DIR
# too (cmake -P; KSE, WORK). A framework that exists only in a temporary folder: its instance and
# function must type, and without --profile-path the framework must be unknown.
cmake_minimum_required(VERSION 3.18)

function(kse_run expect_rc)
  execute_process(COMMAND "${KSE}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_rc)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "kse ${cmd}: exit ${rc}, expected ${expect_rc}\n${out}${err}")
  endif()
  set(kse_output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/profiles/tempfw" "${WORK}/model")
file(WRITE "${WORK}/profiles/tempfw/profile.yaml" [=[
name: tempfw
description: a framework that exists only in this test's temporary folder
types:
  Door:
    members: {open: bool}
instances:
  door: {type: Door}
functions:
  people: {returns: int}
activities:
  ring: {cpp: "static_cast<void>(bb);"}
]=])
file(WRITE "${WORK}/model/bell.live" "bell = (Ring | Wait)+\n")
file(WRITE "${WORK}/model/bell.kse.yaml" [=[
framework: tempfw
transitions:
  "start -> (Ring|Wait)": ""
  "(Ring|Wait)/start -> choice": ""
  "choice -> Ring": "[!door.open && people() > 0]"
  "choice -> Wait": ""
  "Ring -> end": ""
  "Wait -> end": ""
  "(Ring|Wait) -> (Ring|Wait)": ""
  "(Ring|Wait) -> end": ""
activities:
  Ring: ring
  Wait: ring
]=])

kse_run(0 build --profile-path "${WORK}/profiles" -o "${WORK}/out" "${WORK}/model")
if(NOT EXISTS "${WORK}/out/bell_behavior.cc")
  message(FATAL_ERROR "kse build wrote no bell_behavior.cc:\n${kse_output}")
endif()
# The console build mocks the temporary framework, found on the same path.
kse_run(0 build --profile-path "${WORK}/profiles" --framework console -o "${WORK}/out_console" "${WORK}/model")
file(READ "${WORK}/out_console/bell_behavior.cc" text)
if(NOT text MATCHES "bb\\.stubs\\.people")
  message(FATAL_ERROR "the console build of bell does not call the stub of people()")
endif()
# Without the folder the same model names an unknown framework (checked, not silently untyped).
kse_run(1 build -o "${WORK}/out_none" "${WORK}/model")
if(NOT kse_output MATCHES "unknown framework 'tempfw'")
  message(FATAL_ERROR "expected an unknown-framework error without --profile-path:\n${kse_output}")
endif()
message(STATUS "--profile-path reaches the type checks")
