# build_behavior.cmake: `kse build --werror --framework wumpus MODEL -o OUT`, then configures and builds the
# generated CMake project as a user would (cmake -S OUT -B OUT/build && cmake --build OUT/build).
#   -DKSE=kse -DMODEL=models/hunter -DOUT=dir -DKSE_DIR=kse build tree -DGENERATOR=Ninja
#   -DCXX=c++ -DBUILD_TYPE=RelWithDebInfo -DCXX_FLAGS="..." (sanitizers, warnings)
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${out}")
  endif()
endfunction()

run("kse build" "${KSE}" build --werror --framework wumpus "${MODEL}" -o "${OUT}")
run("configuring the generated project" "${CMAKE_COMMAND}" -S "${OUT}" -B "${OUT}/build" -G "${GENERATOR}"
  "-Dkse_DIR=${KSE_DIR}" "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
run("building the generated project" "${CMAKE_COMMAND}" --build "${OUT}/build")
if(NOT EXISTS "${OUT}/build/wumpsim")
  message(FATAL_ERROR "the generated project built no ${OUT}/build/wumpsim")
endif()
