# Builds the equivalence project (cmake -P): `kse build --framework console` of every model in
# MODEL_DIRS into WORK/gen/NAME, then configures and builds WORK/build from project/ (-Werror).
cmake_minimum_required(VERSION 3.18)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}${err}")
  endif()
endfunction()

set(models)
foreach(dir ${MODEL_DIRS})
  get_filename_component(name "${dir}" NAME)
  if(name MATCHES "\\.live$")
    get_filename_component(name "${dir}" NAME_WE)
  endif()
  run("${KSE}" build --framework console -o "${WORK}/gen/${name}" "${dir}")
  list(APPEND models ${name})
endforeach()
string(REPLACE ";" "\\;" models_arg "${models}")
string(REPLACE ";" "\\;" includes_arg "${EXTRA_INCLUDES}")
# CONFIG_FLAGS: kse's own flags of BUILD_TYPE (CI builds with -g1 instead of -g: a third less compiling).
set(config_flags)
if(CONFIG_FLAGS)
  string(TOUPPER "${BUILD_TYPE}" config)
  set(config_flags "-DCMAKE_CXX_FLAGS_${config}=${CONFIG_FLAGS}")
endif()
run("${CMAKE_COMMAND}" -S "${SOURCE}/project" -B "${WORK}/build" -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX}"
    "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Werror ${CXX_FLAGS}" ${config_flags} "-Dkse_DIR=${KSE_DIR}"
    "-DGEN_DIR=${WORK}/gen" "-DMODELS=${models_arg}" "-DEXTRA_INCLUDES=${includes_arg}")
run("${CMAKE_COMMAND}" --build "${WORK}/build")
