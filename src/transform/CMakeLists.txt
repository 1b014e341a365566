# kse_transform: model-to-model passes (Gaia templates, annotation binding, checks, the step plan) and the pass manager.
add_library(kse_transform STATIC
  gaia_pass.cc
  bind_annotations.cc
  check_behavior.cc
  check_types.cc
  pass_manager.cc
  pass_registry.cc
  pipeline_passes.cc
  step_plan.cc)
target_include_directories(kse_transform PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_transform PUBLIC kse_model PRIVATE fmt::fmt $<BUILD_INTERFACE:kse_warnings>)
# The verifier between passes (pass_manager.h): in debug builds, and in every build that builds the tests.
if(CMAKE_BUILD_TYPE STREQUAL "Debug" OR KSE_BUILD_TESTS)
  target_compile_definitions(kse_transform PUBLIC KSE_VERIFY_EACH_PASS)
endif()
