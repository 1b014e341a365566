# Benchmarks of BENCH.md (../../shared/spec): W1-W3 as kse models generated at build time by the
# kse target, each beside a hand-written switch reference in the same binary (kse_bench).
# Only with -DKSE_BUILD_BENCH=ON; `bench/run` configures build/bench and runs everything.
find_package(benchmark REQUIRED)

set(bench_models w1/w1 w2/w2_10 w2/w2_100 w2/w2_1000 w3/w3)
set(bench_generated)
foreach(model ${bench_models})
  get_filename_component(name ${model} NAME)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/models/${model})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/gen/${name})
  add_custom_command(
    OUTPUT ${out}/${name}_behavior.cc ${out}/${name}_behavior.h
    COMMAND $<TARGET_FILE:kse> build ${src}.live -o ${out}
    DEPENDS kse ${src}.live ${src}.kse.yaml
    COMMENT "kse build ${name}"
    VERBATIM)
  list(APPEND bench_generated ${out}/${name}_behavior.cc)
endforeach()

# The generated behaviors: built as a user's project builds them (its own -Wall -Wextra), at -O2.
add_library(kse_bench_behaviors STATIC ${bench_generated})
target_include_directories(kse_bench_behaviors PUBLIC
  ${CMAKE_CURRENT_BINARY_DIR}/gen/w1 ${CMAKE_CURRENT_BINARY_DIR}/gen/w2_10 ${CMAKE_CURRENT_BINARY_DIR}/gen/w2_100
  ${CMAKE_CURRENT_BINARY_DIR}/gen/w2_1000 ${CMAKE_CURRENT_BINARY_DIR}/gen/w3
  ${CMAKE_CURRENT_SOURCE_DIR}/models ${CMAKE_CURRENT_SOURCE_DIR}/models/w1)
target_compile_options(kse_bench_behaviors PRIVATE -Wall -Wextra $<$<BOOL:${KSE_WERROR}>:-Werror>)
target_link_libraries(kse_bench_behaviors PUBLIC kse::runtime)

# W2's switch references: one case per state, written at build time.
set(bench_references)
foreach(n 10 100 1000)
  set(ref_file ${CMAKE_CURRENT_BINARY_DIR}/ref/w2_${n}_reference.h)
  add_custom_command(OUTPUT ${ref_file}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gen_ring_reference.sh ${n} ${ref_file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_ring_reference.sh VERBATIM)
  list(APPEND bench_references ${ref_file})
endforeach()

add_executable(kse_bench bench_main.cc alloc_counter.cc ${bench_references})
target_include_directories(kse_bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/ref)
target_link_libraries(kse_bench PRIVATE kse_bench_behaviors benchmark::benchmark $<BUILD_INTERFACE:kse_warnings>)
