# tests/safety: no code injection into generated C++, and `kse build` output safety (writes only
# inside OUT, leaves OUT as it was on failure, never clobbers files kse did not write).
add_test(NAME safety.HostileNamesAreRejectedAndHostileStringsCompileEscaped
         COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/injection
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/injection -DCXX=${CMAKE_CXX_COMPILER}
                 -DRUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/injection_test.cmake)
set_tests_properties(safety.HostileNamesAreRejectedAndHostileStringsCompileEscaped PROPERTIES TIMEOUT 300)
add_test(NAME safety.BuildWritesOnlyInsideOutAndNeverClobbersUserFiles
         COMMAND ${CMAKE_COMMAND} -DKSE=$<TARGET_FILE:kse> -DMODEL=${PROJECT_SOURCE_DIR}/models/behavior
                 -DPROFILES=${CMAKE_CURRENT_SOURCE_DIR}/profiles -DWORK=${CMAKE_CURRENT_BINARY_DIR}/output
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.cmake)
set_tests_properties(safety.BuildWritesOnlyInsideOutAndNeverClobbersUserFiles PROPERTIES TIMEOUT 120)
