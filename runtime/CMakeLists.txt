# kse_runtime: the statechart engine generated code links. No dependency on the generator.
add_library(kse_runtime STATIC
  src/clock.cc
  src/engine.cc
  src/error.cc
  src/message_hub.cc
  src/observer.cc
  src/threaded_runner.cc)
add_library(kse::runtime ALIAS kse_runtime)
target_include_directories(kse_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(kse_runtime PUBLIC cxx_std_17)
# Position-independent: generated projects link it into loadable modules too (profile build.module).
set_target_properties(kse_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(kse_runtime PUBLIC Threads::Threads PRIVATE $<BUILD_INTERFACE:kse_warnings>)

# Examples: hand-written tables in the shape the C++ emitter generates; built in CI.
add_executable(kse_runtime_example_wumpie examples/wumpie.cc)
target_link_libraries(kse_runtime_example_wumpie PRIVATE kse::runtime $<BUILD_INTERFACE:kse_warnings>)
