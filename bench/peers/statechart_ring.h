// statechart_ring.h: W2's ring of N states in Boost.Statechart, its trace and its timed loop (statechart_w2*.cc).
#pragma once

#include <boost/statechart/event.hpp>
#include <boost/statechart/simple_state.hpp>
#include <boost/statechart/state_machine.hpp>
#include <boost/statechart/transition.hpp>

#include <array>
#include <string>
#include <utility>

#include "peer_bench.h"

namespace bench {
namespace statechart_ring {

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

}  // namespace statechart_ring

template <int N>
uint64_t StatechartRingTrace() {
  statechart_ring::Ring<N> ring;
  ring.initiate();
  const auto text = [&ring] {
    return "S" + std::to_string(statechart_ring::ActiveIndex<N>(ring, std::make_index_sequence<N>()));
  };
  uint64_t h = FoldText(kFnvBasis, text());
  for (int i = 0; i < RingCheckEvents(N); ++i) {
    ring.process_event(statechart_ring::Next());
    h = FoldText(h, text());
  }
  return h;
}

template <int N>
void BenchStatechartRing(benchmark::State& state) {
  statechart_ring::Ring<N> ring;
  ring.initiate();
  const statechart_ring::Next next;
  PeerAllocScope allocs{state};
  for (auto _ : state) ring.process_event(next);
}

}  // namespace bench
