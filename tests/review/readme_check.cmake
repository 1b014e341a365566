# The generated section of a bundled model's README.md must be current: `kse doc --readme --check`.
# With KSE_UPDATE_GOLDENS=1 in the environment (tools/update_goldens) it is rewritten instead.
# Usage: cmake -DKSE=path/to/kse -DMODEL=models/NAME -P readme_check.cmake
if("$ENV{KSE_UPDATE_GOLDENS}" STREQUAL "1")
  execute_process(COMMAND ${KSE} doc --readme ${MODEL} RESULT_VARIABLE status)
else()
  execute_process(COMMAND ${KSE} doc --readme --check ${MODEL} RESULT_VARIABLE status)
endif()
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${MODEL}/README.md: its kse doc section is stale; run: kse doc --readme ${MODEL}")
endif()
