# Trace equivalence of the two engines: every bundled model (for the console framework, which mocks
# any other) and the bench models, each run by the table engine kse::rt::Machine and by its
# generated CompiledMachine side by side over long random operation sequences (equivalence.h).
# One fixture builds them all (a project of its own, like a user's); one test per model runs it.
# Every test here is e2e, and also runs in the sanitizer build (`sanitize`, docs/testing.md).
set_property(DIRECTORY APPEND PROPERTY LABELS e2e sanitize)
file(GLOB model_dirs LIST_DIRECTORIES true "${PROJECT_SOURCE_DIR}/models/*")
set(equivalence_dirs)
set(equivalence_models)
foreach(dir ${model_dirs})
  if(IS_DIRECTORY "${dir}")
    list(APPEND equivalence_dirs "${dir}")
    get_filename_component(name "${dir}" NAME)
    list(APPEND equivalence_models ${name})
  endif()
endforeach()
# (w2_1000 has more states than the emitter compiles a step for: its Behavior runs the table engine.)
foreach(bench w1/w1 w2/w2_10 w2/w2_100 w3/w3)
  list(APPEND equivalence_dirs "${PROJECT_SOURCE_DIR}/bench/models/${bench}.live")
  get_filename_component(name "${bench}" NAME)
  list(APPEND equivalence_models ${name})
endforeach()
# A test-only model (models/mix) with what the bundled ones use little: raise, an event on a
# CONDITION branch, nested choices, loops, a timer, an event transition out of an AND.
list(APPEND equivalence_dirs "${CMAKE_CURRENT_SOURCE_DIR}/models/mix")
list(APPEND equivalence_models mix)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _kse_config)  # the project is built with kse's flags of this type
set(extra "${PROJECT_SOURCE_DIR}/bench/models" "${PROJECT_SOURCE_DIR}/frameworks/wumpus/src")
set(sanitize_flags "")
if(KSE_SANITIZE)
  set(sanitize_flags "-fsanitize=${KSE_SANITIZE} -fno-omit-frame-pointer")
endif()
add_test(NAME StepEquivalence.BuildEveryModelWithBothEngines
  COMMAND ${CMAKE_COMMAND}
    -DKSE=$<TARGET_FILE:kse> -DKSE_DIR=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -DWORK=${work}
    "-DMODEL_DIRS=${equivalence_dirs}" "-DEXTRA_INCLUDES=${extra}" -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCXX_FLAGS=${sanitize_flags}"
    "-DCONFIG_FLAGS=${CMAKE_CXX_FLAGS_${_kse_config}}" -P ${CMAKE_CURRENT_SOURCE_DIR}/build.cmake)
# COST: the longest test; ctest -j starts it first on a clean clone (no timings recorded yet).
set_tests_properties(StepEquivalence.BuildEveryModelWithBothEngines PROPERTIES
  FIXTURES_SETUP step_equivalence TIMEOUT 900 COST 1000)
# W1's moves index a table by `dir` and `next`: the run leaves them to the model.
set(equivalence_args_w1 --keep dir --keep next)
foreach(model ${equivalence_models})
  add_test(NAME StepEquivalence.${model}_CompiledStepTracesEqualTableEngine
    COMMAND ${work}/build/equivalence_${model} ${equivalence_args_${model}})
  set_tests_properties(StepEquivalence.${model}_CompiledStepTracesEqualTableEngine PROPERTIES
    FIXTURES_REQUIRED step_equivalence TIMEOUT 300)
endforeach()
