# kse: statechart-based agent behaviors from liveness formulas to C++.
cmake_minimum_required(VERSION 3.18)
project(kse VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

option(KSE_WERROR "Treat warnings in first-party code as errors" OFF)
option(KSE_BUILD_TESTS "Build the test suite" ON)
include(KseSanitize)
include(KseWarnings)
include(KseFuzz)  # KSE_BUILD_FUZZERS: libFuzzer instrumentation (clang)

find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(utf8cpp REQUIRED)         # UTF-8 validation of model files (libutfcpp-dev)
find_package(nlohmann_json REQUIRED)   # JSON text (nlohmann-json3-dev)
find_package(Threads REQUIRED)

# frameworks/*/tests register tests too: enable testing before the first add_subdirectory
# (a directory added earlier gets no CTestTestfile), and make GTest usable there.
if(KSE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(runtime)
add_subdirectory(grammar)
add_subdirectory(src/model)
add_subdirectory(src/parse)
add_subdirectory(src/transform)
add_subdirectory(src/emit)
add_subdirectory(src/format)
add_subdirectory(src/profile)
add_subdirectory(src/cli)
add_subdirectory(frameworks)
include(KsePackage)  # find_package(kse) for generated projects: build tree and `cmake --install`
add_subdirectory(fuzz)  # libFuzzer targets (KSE_BUILD_FUZZERS); their corpora replay in the test suite

if(KSE_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Benchmarks (bench/, Google Benchmark): not in the default build or test run; `bench/run` uses it.
option(KSE_BUILD_BENCH "Build the benchmarks in bench/" OFF)
if(KSE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
