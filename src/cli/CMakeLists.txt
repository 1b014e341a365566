# The `kse` command: CLI11 subcommands from one table, wiring parse -> transform -> emit.
add_executable(kse main.cc)
target_link_libraries(kse PRIVATE kse_parse kse_transform kse_emit CLI11::CLI11 fmt::fmt $<BUILD_INTERFACE:kse_warnings>)
target_compile_definitions(kse PRIVATE KSE_VERSION="${PROJECT_VERSION}")
