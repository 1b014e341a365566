# kse_profile: the framework profiles: one search path, one loader, the embedded console profile, the console mock.
add_library(kse_profile STATIC
  build_profile.cc
  framework_mock.cc
  profile_search.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_profiles.cc)
# The console profile and its glue template are compiled into kse (profile_search.cc); regenerate when they change.
file(READ ${PROJECT_SOURCE_DIR}/frameworks/console/profile.yaml KSE_CONSOLE_PROFILE_TEXT)
file(READ ${PROJECT_SOURCE_DIR}/frameworks/console/console_main.cc.in KSE_CONSOLE_MAIN_TEMPLATE_TEXT)
configure_file(embedded_profiles.cc.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_profiles.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/frameworks/console/profile.yaml
             ${PROJECT_SOURCE_DIR}/frameworks/console/console_main.cc.in)
target_compile_definitions(kse_profile PRIVATE KSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(kse_profile PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kse_profile PUBLIC kse_parse kse_emit kse_model PRIVATE fmt::fmt $<BUILD_INTERFACE:kse_warnings>)
