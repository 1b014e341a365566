# Emitter tests: printer, namer, the C++ emitter on hand-built charts, goldens, determinism, kse build.
add_executable(emit_unit_test printer_test.cc namer_test.cc cpp_emitter_test.cc)
target_link_libraries(emit_unit_test PRIVATE kse_emit kse_model GTest::gtest_main $<BUILD_INTERFACE:kse_warnings>)
gtest_discover_tests(emit_unit_test)
