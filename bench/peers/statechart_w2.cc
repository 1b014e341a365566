// statechart_w2.cc: W2 (docs/benchmarks.md), the ring S0 ... S(N-1) of one event, in Boost.Statechart, N = 10 and 100.
//
// State I of a ring is the class template S<N, I>, whose one reaction is the transition to S<N, I+1 mod N>.
// (N = 1000 is left out: g++ 12 needs -ftemplate-depth above its 900 for it, and with 5000 it had not
// finished in 600 s on the shared machine, against ~2 minutes allowed.)
#include <boost/statechart/event.hpp>
#include <boost/statechart/simple_state.hpp>
#include <boost/statechart/state_machine.hpp>
#include <boost/statechart/transition.hpp>

#include <array>
#include <string>
#include <utility>

#include "peer_bench.h"

namespace {

namespace sc = boost::statechart;

struct Next : sc::event<Next> {};

template <int N, int I>
struct S;

template <int N>
struct Ring : sc::state_machine<Ring<N>, S<N, 0>> {};

template <int N, int I>
struct S : sc::simple_state<S<N, I>, Ring<N>> {
  using reactions = sc::transition<Next, S<N, (I + 1) % N>>;
};

// The index I of the active S<N, I>, by the type ids Statechart gives its states.
template <int N, size_t... I>
int ActiveIndex(const Ring<N>& ring, std::index_sequence<I...>) {
  static const std::array<decltype(S<N, 0>::static_type()), N> ids = {S<N, static_cast<int>(I)>::static_type()...};
  const auto type = ring.state_begin()->dynamic_type();
  for (int i = 0; i < N; ++i) {
    if (ids[static_cast<size_t>(i)] == type) return i;
  }
  return -1;
}

template <int N>
uint64_t RingTrace() {
  Ring<N> ring;
  ring.initiate();
  const auto text = [&ring] { return "S" + std::to_string(ActiveIndex<N>(ring, std::make_index_sequence<N>())); };
  uint64_t h = bench::FoldText(bench::kFnvBasis, text());
  for (int i = 0; i < bench::RingCheckEvents(N); ++i) {
    ring.process_event(Next());
    h = bench::FoldText(h, text());
  }
  return h;
}

template <int N>
void BenchRing(benchmark::State& state) {
  Ring<N> ring;
  ring.initiate();
  const Next next;
  bench::PeerAllocScope allocs{state};
  for (auto _ : state) ring.process_event(next);
}

void BM_W2_statechart_10(benchmark::State& state) { BenchRing<10>(state); }
void BM_W2_statechart_100(benchmark::State& state) { BenchRing<100>(state); }
BENCHMARK(BM_W2_statechart_10);
BENCHMARK(BM_W2_statechart_100);

const bool registered = bench::RegisterPeer({"W2 ring N=10", "Boost.Statechart", "BM_W2_statechart_10",
                                             "BM_W2_switch_10", &RingTrace<10>, &bench::W2SwitchTrace10}) &&
                        bench::RegisterPeer({"W2 ring N=100", "Boost.Statechart", "BM_W2_statechart_100",
                                             "BM_W2_switch_100", &RingTrace<100>, &bench::W2SwitchTrace100});

}  // namespace
