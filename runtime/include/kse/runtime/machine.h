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
// No heap allocation happens in Start(), Step() or Stop(): all storage is sized at construction.
// The engine executes the chart's step plan (chart.h), computed once by the generator: per state
// its candidates in trial order and its completion test, per transition the state it exits and
// the states it enters in order. It derives none of it; exit alone is structural (the active
// descendants, inner to outer, rule 10).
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

  const State<Bb>& S(StateId s) const { return chart_->states[s]; }
  const Transition<Bb>& T(TransitionId t) const { return chart_->transitions[t]; }
  /// The plan's lists (chart.h): a transition's entry path and entries, a state's completion test.
  const StateId* Path(const Transition<Bb>& t) const { return chart_->lists + t.list_first; }
  const StateId* Entries(const Transition<Bb>& t) const { return chart_->lists + t.list_first + t.path_count; }

  bool Validate();
  bool ValidatePlan();
  bool Fail(ErrorId id, const char* format, int a, int b = 0);
  bool PassRegion(StateId region);
  Try TryRange(int first, int count, Phase phase, int depth);
  Try TryOne(TransitionId id, int depth);
  bool EntersStateTwice() const;
  bool Completed(StateId state) const;
  void FireChain();
  void EnterState(StateId state);
  void ExitState(StateId state);
  void ExitChildrenReverse(StateId first);

  std::int16_t ready_ = 0;  // active states with eventless transitions that have completed (rule 7)
  int chain_len_ = 0;
  std::array<TransitionId, kMaxDepth> chain_{};  // the segments (transition rows) about to fire
};

}  // namespace kse::rt

#include "kse/runtime/machine_impl.h"  // IWYU pragma: export
