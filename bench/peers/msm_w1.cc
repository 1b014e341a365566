// msm_w1.cc: W1 (docs/benchmarks.md) in Boost.MSM, hierarchical (Play and Move submachines) and flattened.
//
// One `Tick` event is one percept -> action cycle: it leaves the last move (or Init), enters Percept
// (which reads the next percept byte on entry), and the completion transitions (`none` rows) of
// Move's choice take the first leaf whose guard holds, running the leaf's move as the transition action.
#include <boost/mpl/vector.hpp>
#include <boost/msm/back/state_machine.hpp>
#include <boost/msm/front/functor_row.hpp>
#include <boost/msm/front/state_machine_def.hpp>

#include "peer_agent.h"
#include "peer_bench.h"

namespace {

namespace msm = boost::msm;
namespace msmf = boost::msm::front;
namespace mpl = boost::mpl;
using bench::Agent;

struct Tick {};

// A guard or an action reads the agent of the machine that runs the row (each front-end has Data()).
template <bool (*Test)(const Agent&)>
struct If {
  template <class Event, class Fsm, class Source, class Target>
  bool operator()(const Event&, Fsm& fsm, Source&, Target&) const {
    return Test(fsm.Data());
  }
};
template <void (*Move)(Agent&, uint64_t&)>
struct Do {
  template <class Event, class Fsm, class Source, class Target>
  void operator()(const Event&, Fsm& fsm, Source&, Target&) const {
    Agent& a = fsm.Data();
    Move(a, a.hash);
  }
};
using DoGrab = Do<&w1::DoGrab<Agent>>;
using DoClimb = Do<&w1::DoClimb<Agent>>;
using DoShoot = Do<&w1::DoShoot<Agent>>;
using DoTurnLeft = Do<&w1::DoTurnLeft<Agent>>;
using DoTurnRight = Do<&w1::DoTurnRight<Agent>>;
using DoForward = Do<&w1::DoForward<Agent>>;
using IfCanGrab = If<&bench::CanGrab>;
using IfCanClimb = If<&bench::CanClimb>;
using IfCanShoot = If<&bench::CanShoot>;
using IfBumped = If<&bench::Bumped>;
using IfBreezy = If<&bench::Breezy>;

struct Init : msmf::state<> {};
struct Grab : msmf::state<> {};
struct Climb : msmf::state<> {};
struct Shoot : msmf::state<> {};
struct TurnLeft : msmf::state<> {};
struct TurnRight : msmf::state<> {};
struct Forward : msmf::state<> {};

// ---- hierarchical: Top = Init, Play; Play = Percept . Move; Move = Choose, then one of six leaves ----

// A submachine takes the agent's address from the machine that enters it.
struct MoveDef : msmf::state_machine_def<MoveDef> {
  Agent* agent = nullptr;
  Agent& Data() { return *agent; }
  template <class Event, class Fsm>
  void on_entry(const Event&, Fsm& play) {
    agent = play.agent;
  }
  struct Choose : msmf::state<> {};  // left at once by the completion row of the first true guard
  using initial_state = Choose;
  // MSM tries the rows of one source and event from the last one up: docs/benchmarks.md's first guard is last.
  struct transition_table : mpl::vector<
                                //        source  event       target     action       guard
                                msmf::Row<Choose, msmf::none, Forward, DoForward>,
                                msmf::Row<Choose, msmf::none, TurnRight, DoTurnRight, IfBreezy>,
                                msmf::Row<Choose, msmf::none, TurnLeft, DoTurnLeft, IfBumped>,
                                msmf::Row<Choose, msmf::none, Shoot, DoShoot, IfCanShoot>,
                                msmf::Row<Choose, msmf::none, Climb, DoClimb, IfCanClimb>,
                                msmf::Row<Choose, msmf::none, Grab, DoGrab, IfCanGrab>> {};
};
using Move = msm::back::state_machine<MoveDef>;

struct PlayDef : msmf::state_machine_def<PlayDef> {
  Agent* agent = nullptr;
  template <class Event, class Fsm>
  void on_entry(const Event&, Fsm& top) {
    agent = &top.agent;
  }
  struct Percept : msmf::state<> {
    template <class Event, class Fsm>
    void on_entry(const Event&, Fsm& play) {
      w1::Percept(*play.agent);
    }
  };
  using initial_state = Percept;
  struct transition_table : mpl::vector<
                                //        source   event       target
                                msmf::Row<Percept, msmf::none, Move>, msmf::Row<Move, Tick, Percept>> {};
};
using Play = msm::back::state_machine<PlayDef>;

struct TopDef : msmf::state_machine_def<TopDef> {
  Agent agent;
  using initial_state = Init;
  struct transition_table : mpl::vector<msmf::Row<Init, Tick, Play>> {};
};
using Hierarchical = msm::back::state_machine<TopDef>;

// ---- flattened: one machine, Init, Percept and the six leaves ----

struct FlatDef : msmf::state_machine_def<FlatDef> {
  Agent agent;
  Agent& Data() { return agent; }
  struct Percept : msmf::state<> {
    template <class Event, class Fsm>
    void on_entry(const Event&, Fsm& fsm) {
      w1::Percept(fsm.agent);
    }
  };
  using initial_state = Init;
  struct transition_table
      : mpl::vector<
            //        source     event       target     action       guard
            msmf::Row<Init, Tick, Percept>, msmf::Row<Grab, Tick, Percept>, msmf::Row<Climb, Tick, Percept>,
            msmf::Row<Shoot, Tick, Percept>, msmf::Row<TurnLeft, Tick, Percept>, msmf::Row<TurnRight, Tick, Percept>,
            msmf::Row<Forward, Tick, Percept>,
            // Move's choice, the first guard last (as in MoveDef).
            msmf::Row<Percept, msmf::none, Forward, DoForward>,
            msmf::Row<Percept, msmf::none, TurnRight, DoTurnRight, IfBreezy>,
            msmf::Row<Percept, msmf::none, TurnLeft, DoTurnLeft, IfBumped>,
            msmf::Row<Percept, msmf::none, Shoot, DoShoot, IfCanShoot>,
            msmf::Row<Percept, msmf::none, Climb, DoClimb, IfCanClimb>,
            msmf::Row<Percept, msmf::none, Grab, DoGrab, IfCanGrab>> {};
};
using Flat = msm::back::state_machine<FlatDef>;

template <class Machine>
uint64_t Trace() {
  Machine m;
  m.start();
  for (int i = 0; i < bench::kW1CheckCycles; ++i) m.process_event(Tick());
  return m.agent.hash;
}

template <class Machine>
void BM_W1(benchmark::State& state) {
  Machine m;
  m.start();
  {
    bench::PeerAllocScope allocs{state};
    for (auto _ : state) m.process_event(Tick());
  }
  benchmark::DoNotOptimize(m.agent.hash);
}

void BM_W1_msm_hierarchical(benchmark::State& state) { BM_W1<Hierarchical>(state); }
void BM_W1_msm_flat(benchmark::State& state) { BM_W1<Flat>(state); }
BENCHMARK(BM_W1_msm_hierarchical);
BENCHMARK(BM_W1_msm_flat);

const bool registered = bench::RegisterPeer({"W1 step", "Boost.MSM (hierarchical)", "BM_W1_msm_hierarchical",
                                             "BM_W1_switch", &Trace<Hierarchical>, &bench::W1SwitchTrace}) &&
                        bench::RegisterPeer({"W1 step", "Boost.MSM (flattened)", "BM_W1_msm_flat", "BM_W1_switch",
                                             &Trace<Flat>, &bench::W1SwitchTrace});

}  // namespace
