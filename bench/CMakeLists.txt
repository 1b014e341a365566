# Benchmarks of docs/benchmarks.md: W1-W3 as kse models generated at build time by the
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

# ---- peers: W1-W3 in Boost.MSM and Boost.Statechart (bench/peers/), the libraries users would pick
# instead, beside the same switch references in a binary of their own (kse_bench_peers), so that a
# machine without Boost still builds kse_bench. Header-only: Debian's libboost-dev. bench/run merges
# its ROW lines into the table. The MSM files are heavy (msm_w2.cc: ~35 CPU s, ~2.6 GB).
find_package(Boost 1.74 CONFIG QUIET)
if(Boost_FOUND)
  set(peer_sources
    peers/peers_main.cc peers/peer_registry.cc
    peers/msm_w1.cc peers/msm_w2.cc peers/msm_w3.cc
    peers/statechart_w1.cc peers/statechart_w2.cc peers/statechart_w3.cc)
  add_executable(kse_bench_peers ${peer_sources} alloc_counter.cc ${bench_references})
  target_include_directories(kse_bench_peers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/peers
    ${CMAKE_CURRENT_SOURCE_DIR}/models/w1 ${CMAKE_CURRENT_BINARY_DIR}/ref)
  # MSM includes headers Boost 1.74 deprecates (boost/detail/no_exceptions_support.hpp, boost/bind.hpp's
  # global placeholders); the notes they print are not about our code.
  target_compile_definitions(kse_bench_peers PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS BOOST_BIND_GLOBAL_PLACEHOLDERS)
  target_link_libraries(kse_bench_peers PRIVATE Boost::headers benchmark::benchmark $<BUILD_INTERFACE:kse_warnings>)
  # g++ 12's -Wuse-after-free misfires on Statechart's intrusive_ptr release, inlined from
  # boost/statechart/detail/counted_base.hpp (a known false positive: boostorg/statechart issue 22).
  set_source_files_properties(peers/statechart_w1.cc peers/statechart_w2.cc peers/statechart_w3.cc
    PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-use-after-free>)
else()
  message(STATUS "Boost headers not found: kse_bench_peers (Boost.MSM, Boost.Statechart) is not built; "
                 "install them with: apt-get install libboost-dev")
endif()
