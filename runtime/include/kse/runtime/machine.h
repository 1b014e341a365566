// Machine<Bb>: the table-driven step of one statechart instance over its own blackboard.
//
// One Step() (the full rules, each with its test, are in docs/semantics.md):
//   1. read the clock (once: every guard of the step sees the same time), note expired timers,
//      take at most one event from the queue;
//   2. run passes until one fires nothing. A pass walks the active regions from the root down;
//      in each region (an active OR state with active child c), in this order:
//        a. event transitions out of c (outer levels first: they preempt the inside),
//        b. the inside of c (an OR: its region; an AND: each region in model order),
//        c. eventless transitions out of c, only if c has completed (basic: always; OR: its END
//           is active; AND: every region is at its END);
//      a region fires at most one (compound) transition per pass. Candidates of one state are
//      tried guarded first, then unguarded, each in model order; a CONDITION target fires only
//      with an enabled branch (guarded branches in order, an unguarded one as the else).
//      A transition is deferred (its region waits for the next step) when it would enter a basic
//      state in a region that already ran an activity in this step, or enter a state that was
//      already entered in this step. So every loop advances at most one iteration per step, and a
//      step fires at most one transition per state of the chart.
//   3. the event is spent after the pass in which it fired something; an event whose transition
//      was deferred goes back to the head of the queue; any other unused event is discarded.
// No heap allocation happens in Start(), Step() or Stop(): all storage is sized at construction,
// where the tables are also indexed once (per transition its least common ancestor, the state to
// exit and where entry starts; per state its candidates in trial order), so a step recomputes none.
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <initializer_list>
#include <vector>

#include "kse/runtime/chart.h"
#include "kse/runtime/chart_engine.h"
#include "kse/runtime/engine.h"

namespace kse::rt {

template <class Bb>
class Machine final : public ChartEngine<Bb> {
  using Base = ChartEngine<Bb>;

 public:
  /// Checks the chart (OnError and IsValid() == false when broken) and sizes all storage.
  /// `chart`, `blackboard` and `clock` must outlive the machine.
  Machine(const Chart<Bb>& chart, Bb& blackboard, Clock& clock, const Options& options = {});

  void Start() override;
  void Stop() override;
  StepResult Step() override;
  /// Post(event, payload) then Step(), the event bypassing the queue when it is empty (same step).
  StepResult Dispatch(EventId event, const Payload& payload = {}) {
    if (!this->PreloadEvent(event, payload)) this->Post(event, payload);
    return Step();
  }
  std::size_t HeapBytes() const override;

  /// Test hook: makes `leaves` and their ancestors the active configuration of a running machine,
  /// without running activities or notifying the observer; an OR without a listed descendant rests
  /// at its START, as does every unlisted AND region. Then Post() an event and Step() once. False
  /// (and the machine stopped) if two leaves are siblings in one OR or a leaf is out of range.
  bool SetConfigurationForTest(std::initializer_list<StateId> leaves);

 private:
  // What the step names unqualified from its base (a dependent one: lookup needs the names).
  using Base::active_;
  using Base::active_child_;
  using Base::bb_;
  using Base::BeginRun;
  using Base::chart_;
  using Base::current_;
  using Base::DeferEvent;
  using Base::EndPass;
  using Base::EndRun;
  using Base::entered_;
  using Base::EventAvailable;
  using Base::event_fired_in_pass_;
  using Base::Finish;
  using Base::fired_;
  using Base::in_step_;
  using Base::Index;
  using Base::InRange;
  using Base::livelock_;
  using Base::max_microsteps_;
  using Base::MayStart;
  using Base::MayStop;
  using Base::observer_;
  using Base::PlaceConfiguration;
  using Base::ran_activity_;
  using Base::Report;
  using Base::ReportLivelock;
  using Base::running_;
  using Base::stamp_;
  using Base::Started;
  using Base::Stopped;
  using Base::valid_;

  enum class Try : std::uint8_t { kNo, kDeferred, kFire };
  enum class Phase : std::uint8_t { kEvent, kEventless, kBranch };

  /// Derived at construction from the tables (static facts the step would otherwise recompute):
  /// a transition as the step tries and fires it.
  struct Candidate {
    Guard<Bb> guard;
    Action<Bb> action;
    TransitionId id;        // its row in the chart's transition table
    EventId event;
    StateId target;
    StateId lca;            // the least common proper ancestor (never an AND) of source and target
    StateId top;            // the state to exit: the source's ancestor (or itself) just below lca
    StateId first;          // where entry starts upwards: the target, or a CONDITION target's parent
    StateId target_parent;  // whose region an entered basic target runs its activity in
    Kind target_kind;
  };
  /// Per state: its candidates in trial order (guarded first, model order inside) as ranges of cand_.
  struct StateInfo {
    std::int16_t event_first = 0, event_count = 0;          // transitions with an event
    std::int16_t eventless_first = 0, eventless_count = 0;  // eventless transitions
    std::int16_t branch_first = 0, branch_count = 0;        // a CONDITION's branches (all its rows)
    StateId start = kNoState;                               // an OR's START child
    std::int8_t ready_weight = 0;  // ready_ change on entry (basic, START: own eventless rows; END: its OR's)
    bool ready_and = false;        // an END in a region of an AND with eventless rows: that AND may complete
  };

  const State<Bb>& S(StateId s) const { return chart_->states[s]; }
  const Transition<Bb>& T(TransitionId t) const { return chart_->transitions[t]; }

  bool Validate();
  void BuildIndex();
  bool Fail(ErrorId id, const char* format, int a, int b = 0);
  bool PassRegion(StateId region);
  Try TryRange(int first, int count, Phase phase, int depth);
  Try TryOne(int candidate, int depth);
  bool EntersStateTwice() const;
  bool Completed(StateId state) const;
  void FireChain();
  void EnterState(StateId state);
  void EnterInside(StateId state);
  void EnterDefault(StateId state) {
    EnterState(state);
    EnterInside(state);
  }
  void EnterPath(const StateId* path, int j, bool default_at_end);
  void ExitState(StateId state);
  void ExitChildrenReverse(StateId first);
  StateId Lca(StateId a, StateId b) const;

  std::int16_t ready_ = 0;  // active states with eventless transitions that have completed (rule 7)
  int chain_len_ = 0;
  std::array<std::int16_t, kMaxDepth> chain_{};   // the segments (indices into cand_) about to fire
  std::vector<Candidate> cand_;                   // every transition, grouped by source in trial order
  std::vector<StateInfo> info_;                   // per state: its candidate ranges
};

}  // namespace kse::rt

#include "kse/runtime/machine_impl.h"  // IWYU pragma: export
