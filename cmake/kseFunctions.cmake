# kse_add_behavior(TARGET MODEL FRAMEWORK [OUTPUT_DIR]): generates C++ for MODEL (a .live file or a
# folder holding one) with `kse build --framework FRAMEWORK` and adds the static library TARGET built
# from it (and, unless KSE_NO_HOST is ON, the profile's host program as TARGET_<host>).
#
# The model is generated at configure time and the model's files are configure dependencies, so
# editing the .live or .kse.yaml regenerates on the next build, as protobuf's and Qt's generators do.
# OUTPUT_DIR defaults to ${CMAKE_CURRENT_BINARY_DIR}/TARGET. An OUTPUT_DIR in the build tree holds
# only generated files: an activity without an implementation would get a skeleton there, a file of
# the user's that `rm -rf build` deletes, so kse_add_behavior refuses it (`kse build --no-user-files`)
# and says where the code goes: bound in the .kse.yaml to a function in a .cc beside the model, or an
# OUTPUT_DIR outside the build tree (the skeletons there survive regeneration).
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

  # In the build tree (unless it is the source tree too: an in-source build), no file of the user's.
  get_filename_component(real_out "${out}" REALPATH)
  get_filename_component(real_binary "${CMAKE_BINARY_DIR}" REALPATH)
  get_filename_component(real_source "${CMAKE_SOURCE_DIR}" REALPATH)
  string(FIND "${real_out}/" "${real_binary}/" in_build_tree)
  set(no_user_files "")
  if(in_build_tree EQUAL 0 AND NOT real_binary STREQUAL real_source)
    set(no_user_files --no-user-files)
  endif()
  execute_process(
    COMMAND "${KSE_EXECUTABLE}" build --framework "${framework}" ${no_user_files} -o "${out}" "${model}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0 AND no_user_files AND stderr MATCHES "--no-user-files forbids")
    file(RELATIVE_PATH model_rel "${CMAKE_CURRENT_SOURCE_DIR}" "${model}")
    message(FATAL_ERROR "kse_add_behavior(${target}): the model needs code of yours, and ${out} is in the build "
            "tree, where `rm -rf build` would delete it.\n${stderr}"
            "Or keep the skeletons in the source tree:\n"
            "  kse_add_behavior(${target} ${model_rel} ${framework} \${CMAKE_CURRENT_SOURCE_DIR}/${target})")
  elseif(NOT rc EQUAL 0)
    message(FATAL_ERROR "kse_add_behavior(${target}): kse build failed:\n${stderr}${stdout}")
  endif()
  set(KSE_BEHAVIOR_TARGET "${target}")
  add_subdirectory("${out}" "${CMAKE_CURRENT_BINARY_DIR}/${target}-build")
endfunction()
