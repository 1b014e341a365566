# kse_format: the canonical layouts of `.live` and `.kse.yaml` files (`kse fmt`). Depends on
# kse_model only: the YAML key positions come from kse_parse through model/yaml_layout.h.
add_library(kse_format STATIC
  liveness_formatter.cc
  annotations_formatter.cc
  line_diff.cc)
target_include_directories(kse_format PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_format PUBLIC kse_model PRIVATE $<BUILD_INTERFACE:kse_warnings>)
