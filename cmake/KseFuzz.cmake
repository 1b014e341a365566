# KSE_BUILD_FUZZERS=ON (clang only): instruments every target for libFuzzer with ASan and UBSan;
# fuzz/ then builds the kse_fuzz_* targets (tools/run-fuzz, docs/robustness.md).
option(KSE_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(KSE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KSE_BUILD_FUZZERS needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(KSE_SANITIZE)
    message(FATAL_ERROR "KSE_BUILD_FUZZERS brings its own sanitizers (address,undefined): leave KSE_SANITIZE empty")
  endif()
  # Clang rejects one inline constructor of the ANTLR 4.9 runtime headers (misc/InterpreterDataReader.h
  # default-constructs a dfa::Vocabulary whose const members make that constructor deleted; g++
  # accepts it). kse never uses it: compile against a copy of the headers with it deleted.
  set(_kse_antlr_copy ${CMAKE_BINARY_DIR}/antlr4-runtime-clang)
  if(NOT EXISTS ${_kse_antlr_copy}/misc/InterpreterDataReader.h)
    file(COPY /usr/include/antlr4-runtime/ DESTINATION ${_kse_antlr_copy})
    file(READ ${_kse_antlr_copy}/misc/InterpreterDataReader.h _kse_text)
    string(REPLACE "InterpreterData() {};" "InterpreterData() = delete;" _kse_text "${_kse_text}")
    file(WRITE ${_kse_antlr_copy}/misc/InterpreterDataReader.h "${_kse_text}")
  endif()
  include_directories(BEFORE SYSTEM ${_kse_antlr_copy})
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
