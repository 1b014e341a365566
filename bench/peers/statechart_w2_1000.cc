// statechart_w2_1000.cc: W2 (BENCH.md) in Boost.Statechart for N = 1000 (the ring of statechart_ring.h).
#include "statechart_ring.h"

namespace {

void BM_W2_statechart_1000(benchmark::State& state) { bench::BenchStatechartRing<1000>(state); }
BENCHMARK(BM_W2_statechart_1000);

const bool registered =
    bench::RegisterPeer({"W2 ring N=1000", "Boost.Statechart", "BM_W2_statechart_1000", "BM_W2_switch_1000",
                         &bench::StatechartRingTrace<1000>, &bench::W2SwitchTrace1000});

}  // namespace
