# The kse CMake package, in two flavours: the build tree's (generated projects built against this
# kse build find it through kse_location.cmake) and the installed one (`cmake --install`).
include(CMakePackageConfigHelpers)

# Sanitized kse builds instrument the runtime library; whoever links it must link the runtime too.
if(KSE_SANITIZE)
  target_link_options(kse_runtime INTERFACE -fsanitize=${KSE_SANITIZE})
endif()
set_target_properties(kse_runtime PROPERTIES EXPORT_NAME runtime)

# ---- build tree: <build>/kseConfig.cmake ----
set(_kse_sanitize_link "")
if(KSE_SANITIZE)
  set(_kse_sanitize_link "-fsanitize=${KSE_SANITIZE}")
endif()
set(KSE_PACKAGE_FLAVOR "build-tree")
set(KSE_PACKAGE_BODY "set(KSE_FRAMEWORKS_DIR \"${PROJECT_SOURCE_DIR}/frameworks\")
set(KSE_EXECUTABLE \"$<TARGET_FILE:kse>\")
if(NOT TARGET kse::runtime)
  add_library(kse::runtime STATIC IMPORTED)
  set_target_properties(kse::runtime PROPERTIES
    IMPORTED_LOCATION \"$<TARGET_FILE:kse_runtime>\"
    INTERFACE_INCLUDE_DIRECTORIES \"${PROJECT_SOURCE_DIR}/runtime/include\"
    INTERFACE_COMPILE_FEATURES cxx_std_17
    INTERFACE_LINK_LIBRARIES \"Threads::Threads\"
    INTERFACE_LINK_OPTIONS \"${_kse_sanitize_link}\")
endif()")
configure_file(${PROJECT_SOURCE_DIR}/cmake/kseConfig.cmake.in ${PROJECT_BINARY_DIR}/kseConfig.cmake.gen @ONLY)
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/kseConfig.cmake INPUT ${PROJECT_BINARY_DIR}/kseConfig.cmake.gen)
configure_file(${PROJECT_SOURCE_DIR}/cmake/kseFunctions.cmake ${PROJECT_BINARY_DIR}/kseFunctions.cmake COPYONLY)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/kseConfigVersion.cmake COMPATIBILITY SameMinorVersion)

# ---- installed: <prefix>/lib/cmake/kse ----
set(KSE_PACKAGE_FLAVOR "installed")
set(KSE_PACKAGE_BODY "get_filename_component(_kse_prefix \"\${CMAKE_CURRENT_LIST_DIR}/../../..\" ABSOLUTE)
set(KSE_FRAMEWORKS_DIR \"\${_kse_prefix}/share/kse/frameworks\")
set(KSE_EXECUTABLE \"\${_kse_prefix}/bin/kse\")
if(NOT TARGET kse::runtime)
  include(\"\${CMAKE_CURRENT_LIST_DIR}/kseTargets.cmake\")
endif()")
configure_file(${PROJECT_SOURCE_DIR}/cmake/kseConfig.cmake.in ${PROJECT_BINARY_DIR}/install/kseConfig.cmake @ONLY)

include(GNUInstallDirs)
install(TARGETS kse RUNTIME DESTINATION bin)
install(TARGETS kse_runtime EXPORT kseTargets ARCHIVE DESTINATION lib INCLUDES DESTINATION include)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/ DESTINATION include)
install(EXPORT kseTargets NAMESPACE kse:: DESTINATION lib/cmake/kse)
install(FILES ${PROJECT_BINARY_DIR}/install/kseConfig.cmake ${PROJECT_BINARY_DIR}/kseConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/kseFunctions.cmake
        DESTINATION lib/cmake/kse)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/frameworks/ DESTINATION share/kse/frameworks
        PATTERN tests EXCLUDE PATTERN CMakeLists.txt EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/schemas/ DESTINATION share/kse/schemas)  # `kse scaffold` points here
install(FILES ${PROJECT_SOURCE_DIR}/docs/profiles.md DESTINATION share/doc/kse OPTIONAL)
