# kse_add_behavior(TARGET MODEL FRAMEWORK [OUTPUT_DIR]): generates C++ for MODEL (a .live file or a
# folder holding one) with `kse build --framework FRAMEWORK` and adds the static library TARGET built
# from it (and, unless KSE_NO_HOST is ON, the profile's host program as TARGET_<host>).
#
# The model is generated at configure time and the model's files are configure dependencies, so
# editing the .live or .kse.yaml regenerates on the next build, as protobuf's and Qt's generators do.
# OUTPUT_DIR defaults to ${CMAKE_CURRENT_BINARY_DIR}/TARGET; user-owned activity skeletons there
# survive regeneration.
function(kse_add_behavior target model framework)
  if(ARGC GREATER 3)
    set(out "${ARGV3}")
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  endif()
  get_filename_component(model "${model}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  get_filename_component(out "${out}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  if(IS_DIRECTORY "${model}")
    set(model_dir "${model}")
  else()
    get_filename_component(model_dir "${model}" DIRECTORY)
  endif()
  file(GLOB model_files "${model_dir}/*.live" "${model_dir}/*.kse.yaml")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${model_files})
  execute_process(
    COMMAND "${KSE_EXECUTABLE}" build --framework "${framework}" -o "${out}" "${model}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "kse_add_behavior(${target}): kse build failed:\n${stderr}${stdout}")
  endif()
  set(KSE_BEHAVIOR_TARGET "${target}")
  add_subdirectory("${out}" "${CMAKE_CURRENT_BINARY_DIR}/${target}-build")
endfunction()
