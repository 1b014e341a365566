# The `kse` command: CLI11 subcommands from one table, wiring parse -> transform -> emit.
add_library(kse_cli STATIC
  pipeline.cc
  annotation_stage.cc
  scaffold.cc
  scaffold_command.cc
  check_command.cc
  graph_command.cc)
target_compile_definitions(kse_cli PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(kse_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_cli PUBLIC kse_parse kse_transform kse_emit CLI11::CLI11 fmt::fmt PRIVATE $<BUILD_INTERFACE:kse_warnings>)

add_executable(kse main.cc)
target_link_libraries(kse PRIVATE kse_cli $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse PRIVATE KSE_VERSION="${PROJECT_VERSION}")
