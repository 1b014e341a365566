# build_behavior.cmake: `kse build --werror --framework wumpus MODEL -o OUT`, then configures and builds the
# generated CMake project as a user would (cmake -S OUT -B OUT/build && cmake --build OUT/build).
#   -DKSE=kse -DMODEL=models/hunter -DOUT=dir -DKSE_DIR=kse build tree -DGENERATOR=Ninja
#   -DCXX=c++ -DBUILD_TYPE=RelWithDebInfo -DCXX_FLAGS="..." (sanitizers, warnings)
#   [-DCONFIG_FLAGS="-O2 -g1 -DNDEBUG"] (kse's own flags of BUILD_TYPE, for the same debug information)
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${out}")
  endif()
endfunction()

set(config_flags)
if(CONFIG_FLAGS)
  string(TOUPPER "${BUILD_TYPE}" config)
  set(config_flags "-DCMAKE_CXX_FLAGS_${config}=${CONFIG_FLAGS}")
endif()
run("kse build" "${KSE}" build --werror --framework wumpus "${MODEL}" -o "${OUT}")
run("configuring the generated project" "${CMAKE_COMMAND}" -S "${OUT}" -B "${OUT}/build" -G "${GENERATOR}"
  "-Dkse_DIR=${KSE_DIR}" "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" ${config_flags})
run("building the generated project" "${CMAKE_COMMAND}" --build "${OUT}/build")
if(NOT EXISTS "${OUT}/build/wumpsim")
  message(FATAL_ERROR "the generated project built no ${OUT}/build/wumpsim")
endif()
