// statechart_w2.cc: W2 (BENCH.md), the flat ring S0 ... S(N-1) of one event `Next`, in Boost.Statechart for N = 10 and 100.
//
// State I of a ring is the class template S<N, I>, whose one reaction is the transition to S<N, I+1 mod N>.
// N = 1000 is in statechart_w2_1000.cc, a file of its own: it alone takes minutes to compile.
#include "statechart_ring.h"

namespace {

void BM_W2_statechart_10(benchmark::State& state) { bench::BenchStatechartRing<10>(state); }
void BM_W2_statechart_100(benchmark::State& state) { bench::BenchStatechartRing<100>(state); }
BENCHMARK(BM_W2_statechart_10);
BENCHMARK(BM_W2_statechart_100);

const bool registered =
    bench::RegisterPeer({"W2 ring N=10", "Boost.Statechart", "BM_W2_statechart_10", "BM_W2_switch_10",
                         &bench::StatechartRingTrace<10>, &bench::W2SwitchTrace10}) &&
    bench::RegisterPeer({"W2 ring N=100", "Boost.Statechart", "BM_W2_statechart_100", "BM_W2_switch_100",
                         &bench::StatechartRingTrace<100>, &bench::W2SwitchTrace100});

}  // namespace
