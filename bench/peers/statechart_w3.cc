// statechart_w3.cc: W3 (docs/benchmarks.md), four orthogonal regions of A -> B -> C -> A on `tick`, in
// Boost.Statechart.
//
// Statechart delivers an event to the active leaves one after the other and stops at the first that
// consumes it, so a `Tick` alone would move region 0 only. Each region's reaction therefore hands the
// tick on to the next region with post_event (a `Relay<R>` for region R), which the machine
// processes before process_event(Tick) returns: one Tick moves all four.
#include <boost/mpl/list.hpp>
#include <boost/statechart/custom_reaction.hpp>
#include <boost/statechart/event.hpp>
#include <boost/statechart/simple_state.hpp>
#include <boost/statechart/state_machine.hpp>

#include <string>
#include <type_traits>

#include "peer_bench.h"

namespace {

namespace sc = boost::statechart;
namespace mpl = boost::mpl;

struct Tick : sc::event<Tick> {};
template <int R>
struct Relay : sc::event<Relay<R>> {};
/// What moves region R: the user's Tick for region 0, the relay of the region before it otherwise.
template <int R>
using RegionTick = std::conditional_t<R == 0, Tick, Relay<R>>;

template <int R, int K>
struct Leaf;
struct Running;
struct Machine : sc::state_machine<Machine, Running> {};
struct Running : sc::simple_state<Running, Machine, mpl::list<Leaf<0, 0>, Leaf<1, 0>, Leaf<2, 0>, Leaf<3, 0>>> {};

/// State K (0 A, 1 B, 2 C) of region R.
template <int R, int K>
struct Leaf : sc::simple_state<Leaf<R, K>, Running::orthogonal<R>> {
  using reactions = sc::custom_reaction<RegionTick<R>>;
  sc::result react(const RegionTick<R>&) {
    if constexpr (R < 3) this->post_event(Relay<R + 1>());
    return this->template transit<Leaf<R, (K + 1) % 3>>();
  }
};

// "A,B,C,A": the active leaf of each region, by the type ids Statechart gives its states.
template <int R>
void Name(const sc::detail::rtti_policy::id_type type, std::string& text) {
  if (type == Leaf<R, 0>::static_type()) text[2 * R] = 'A';
  if (type == Leaf<R, 1>::static_type()) text[2 * R] = 'B';
  if (type == Leaf<R, 2>::static_type()) text[2 * R] = 'C';
}
std::string Text(const Machine& m) {
  std::string text = "?,?,?,?";
  for (auto it = m.state_begin(); it != m.state_end(); ++it) {
    Name<0>(it->dynamic_type(), text);
    Name<1>(it->dynamic_type(), text);
    Name<2>(it->dynamic_type(), text);
    Name<3>(it->dynamic_type(), text);
  }
  return text;
}

uint64_t Trace() {
  Machine m;
  m.initiate();
  uint64_t h = bench::FoldText(bench::kFnvBasis, Text(m));
  for (int i = 0; i < bench::kW3CheckTicks; ++i) {
    m.process_event(Tick());
    h = bench::FoldText(h, Text(m));
  }
  return h;
}

void BM_W3_statechart(benchmark::State& state) {
  Machine m;
  m.initiate();
  const Tick tick;
  bench::PeerAllocScope allocs{state};
  for (auto _ : state) m.process_event(tick);
}
BENCHMARK(BM_W3_statechart);

const bool registered = bench::RegisterPeer(
    {"W3 4 regions x 3", "Boost.Statechart", "BM_W3_statechart", "BM_W3_switch", &Trace, &bench::W3SwitchTrace});

}  // namespace
