# kse_parse: readers of .live, .kse.yaml and profile.yaml. The only library that sees ANTLR or yaml-cpp.
add_library(kse_parse STATIC
  profile_loader.cc
  file_reader.cc
  liveness_checks.cc
  liveness_parser.cc
  utf8.cc
  trans_expr_parser.cc
  annotations_loader.cc
  yaml_layout_reader.cc
  yaml_document_check.cc
  yaml_keys.cc)
target_include_directories(kse_parse PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_parse PUBLIC kse_model PRIVATE kse_grammar yaml-cpp fmt::fmt utf8cpp $<BUILD_INTERFACE:kse_warnings>)
