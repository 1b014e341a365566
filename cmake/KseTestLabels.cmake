# kse_label_discovered_tests(TARGET LABEL...): adds LABELs to every test gtest_discover_tests(TARGET)
# found. Its own PROPERTIES option takes one label only (a list there is split into properties).
function(kse_label_discovered_tests target)
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  list(JOIN ARGN ";" labels)
  # ctest includes this after the discovered tests' own file, which sets ${target}_TESTS.
  file(WRITE ${script} "if(${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${labels}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()
