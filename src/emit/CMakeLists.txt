# kse_emit: the emitter interface, the output context and every emitter (one folder each).
add_library(kse_emit STATIC
  cpp/cpp_emitter.cc
  cpp/cpp_files.cc
  cpp/cpp_plan.cc
  cpp/cpp_project.cc
  cpp/cpp_step.cc
  cpp/cpp_tables.cc
  namer.cc
  printer.cc
  output_context.cc
  emitter_registry.cc
  dot/dot_emitter.cc
  json/json_emitter.cc
  mermaid/mermaid_emitter.cc
  diff/diff_report.cc
  doc/doc_page.cc)
target_include_directories(kse_emit PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_emit PUBLIC kse_model fmt::fmt PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:kse_warnings>)
