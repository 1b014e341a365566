// statechart_w1.cc: W1 (docs/benchmarks.md) in Boost.Statechart: Init, then Play = Percept . Move, Move's six leaves.
//
// One `Tick` is one percept -> action cycle. Statechart has neither completion transitions nor choice
// pseudo-states: Percept reads the percept on entry and posts `Perceived` to itself, and its custom
// reaction to it is the choice (the first true guard's transit<>, as the library's FAQ has junctions
// written). Each leaf makes its move on entry.
#include <boost/statechart/custom_reaction.hpp>
#include <boost/statechart/event.hpp>
#include <boost/statechart/simple_state.hpp>
#include <boost/statechart/state.hpp>
#include <boost/statechart/state_machine.hpp>
#include <boost/statechart/transition.hpp>

#include "peer_agent.h"
#include "peer_bench.h"

namespace {

namespace sc = boost::statechart;
using bench::Agent;

struct Tick : sc::event<Tick> {};
struct Perceived : sc::event<Perceived> {};

struct Init;
struct Play;
struct Percept;
struct Move;
struct Forward;

struct Machine : sc::state_machine<Machine, Init> {
  Agent agent;
};

struct Init : sc::simple_state<Init, Machine> {
  using reactions = sc::transition<Tick, Play>;
};

struct Play : sc::simple_state<Play, Machine, Percept> {};

struct Percept : sc::state<Percept, Play> {
  using reactions = sc::custom_reaction<Perceived>;
  explicit Percept(my_context ctx) : my_base(ctx) {
    w1::Percept(context<Machine>().agent);
    post_event(Perceived());
  }
  sc::result react(const Perceived&);
};

// Move is entered through Percept's choice, which names the leaf; its default leaf is the else branch.
struct Move : sc::simple_state<Move, Play, Forward> {
  using reactions = sc::transition<Tick, Percept>;
};

/// A leaf of Move: it makes its move (one of w1_agent.h's) on entry.
template <void (*MoveOf)(Agent&, uint64_t&)>
struct Leaf : sc::state<Leaf<MoveOf>, Move> {
  using Base = sc::state<Leaf<MoveOf>, Move>;
  explicit Leaf(typename Base::my_context ctx) : Base(ctx) {
    Agent& a = this->template context<Machine>().agent;
    MoveOf(a, a.hash);
  }
};
struct Grab : Leaf<&w1::DoGrab<Agent>> {
  using Leaf::Leaf;
};
struct Climb : Leaf<&w1::DoClimb<Agent>> {
  using Leaf::Leaf;
};
struct Shoot : Leaf<&w1::DoShoot<Agent>> {
  using Leaf::Leaf;
};
struct TurnLeft : Leaf<&w1::DoTurnLeft<Agent>> {
  using Leaf::Leaf;
};
struct TurnRight : Leaf<&w1::DoTurnRight<Agent>> {
  using Leaf::Leaf;
};
struct Forward : Leaf<&w1::DoForward<Agent>> {
  using Leaf::Leaf;
};

sc::result Percept::react(const Perceived&) {
  const Agent& a = context<Machine>().agent;
  if (bench::CanGrab(a)) return transit<Grab>();
  if (bench::CanClimb(a)) return transit<Climb>();
  if (bench::CanShoot(a)) return transit<Shoot>();
  if (bench::Bumped(a)) return transit<TurnLeft>();
  if (bench::Breezy(a)) return transit<TurnRight>();
  return transit<Forward>();
}

uint64_t Trace() {
  Machine m;
  m.initiate();
  for (int i = 0; i < bench::kW1CheckCycles; ++i) m.process_event(Tick());
  return m.agent.hash;
}

void BM_W1_statechart(benchmark::State& state) {
  Machine m;
  m.initiate();
  {
    bench::PeerAllocScope allocs{state};
    for (auto _ : state) m.process_event(Tick());
  }
  benchmark::DoNotOptimize(m.agent.hash);
}
BENCHMARK(BM_W1_statechart);

const bool registered = bench::RegisterPeer(
    {"W1 step", "Boost.Statechart", "BM_W1_statechart", "BM_W1_switch", &Trace, &bench::W1SwitchTrace});

}  // namespace
