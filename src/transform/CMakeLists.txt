# kse_transform: model-to-model passes (Gaia templates, annotation binding, checks).
add_library(kse_transform STATIC
  gaia_pass.cc
  bind_annotations.cc
  check_behavior.cc
  check_types.cc
  pass_registry.cc
  step_plan.cc)
target_include_directories(kse_transform PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_transform PUBLIC kse_model PRIVATE fmt::fmt $<BUILD_INTERFACE:kse_warnings>)
