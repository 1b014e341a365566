# kse_model: the types every stage shares. Depends on nothing but the standard library.
add_library(kse_model STATIC
  cpp_names.cc
  diagnostics.cc
  liveness_ast.cc
  model_diff.cc
  source_files.cc
  statechart.cc
  statechart_printer.cc
  statechart_verifier.cc
  suggest.cc
  trans_expr.cc)
target_include_directories(kse_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_model PRIVATE $<BUILD_INTERFACE:kse_warnings>)
