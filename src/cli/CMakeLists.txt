# The `kse` command: CLI11 subcommands from one table, wiring parse -> transform -> emit.
add_library(kse_cli STATIC
  pipeline.cc
  pipeline_inputs.cc
  scaffold.cc
  atomic_file.cc
  file_text.cc
  scaffold_command.cc
  check_command.cc
  graph_command.cc
  graph_svg.cc
  diff_command.cc
  diff_git.cc
  doc_command.cc
  build_command.cc
  frameworks_command.cc
  fmt_command.cc
  fmt_file.cc
  output_fs.cc
  output_lock.cc
  output_recovery.cc
  output_writer.cc)
target_compile_definitions(kse_cli PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KSE_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_include_directories(kse_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_cli PUBLIC kse_parse kse_transform kse_emit kse_format kse_profile CLI11::CLI11 fmt::fmt PRIVATE $<BUILD_INTERFACE:kse_warnings>)

add_executable(kse main.cc)
target_link_libraries(kse PRIVATE kse_cli $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse PRIVATE KSE_VERSION="${PROJECT_VERSION}")
