// CompiledMachine<Bb>: the base of a step the C++ emitter generates as straight-line code.
//
// The generated class (`NAME::CompiledMachine`, src/emit/cpp/cpp_step.cc) derives from it and
// implements Start(), Stop() and Step() with one function per region (a `switch` on its active
// child), per composite state's exit and per CONDITION, written in the inline pieces below with the
// chart's ids as constants. What
// both engines share is in ChartEngine<Bb> (chart_engine.h): the per-state storage the step writes
// (ConfigurationStore: active flag, active child, the deferral stamps of rule 13), the step's
// prologue and epilogue, the livelock bound, and the cold paths that read the chart's tables (names,
// paths, ActiveConfiguration, SetConfigurationForTest). This base adds the compiled step's own
// pieces: the per-pass event, the clock rule below, the once-per-chart table check. The tables stay
// the source of names and structure; the step never reads them.
//
// It implements the same rules as Machine<Bb> (docs/semantics.md), which stays the reference
// engine: tests/step_equivalence runs both side by side on every bundled model and compares their
// full traces. Differences in cost, not in behaviour:
//  * no `ready_` count: a pass that can fire nothing is a few compares here, cheaper than the
//    bookkeeping that skips it in the table engine;
//  * the deferral stamps are written only for the states a transition's entry path can contain and
//    the regions a transition can enter a basic state in (the only ones ever compared);
//  * a chart without timers does not read the clock in Step() (no guard can see the time: rule 4
//    holds trivially), so NowMs() stays at the time of Start() and a clock going backwards is not
//    reported (E300) there; with timers the clock is read once per step, as in the table engine.
#pragma once

#include <array>
#include <atomic>
#include <initializer_list>

#include "kse/runtime/chart.h"
#include "kse/runtime/chart_engine.h"
#include "kse/runtime/engine.h"
#include "kse/runtime/machine.h"

namespace kse::rt {

template <class Bb>
class CompiledMachine : public ChartEngine<Bb> {
  using Base = ChartEngine<Bb>;

 public:
  std::size_t HeapBytes() const override { return this->ServiceHeapBytes() + this->ConfigurationHeapBytes(); }

  /// The same test hook as Machine<Bb>::SetConfigurationForTest (see there).
  bool SetConfigurationForTest(std::initializer_list<StateId> leaves) { return this->PlaceConfiguration(leaves); }

 protected:
  /// What a candidate search found (rule 13: a deferred candidate blocks the lower-priority ones).
  enum class Try : std::uint8_t { kNo, kDeferred, kFire };
  /// pass_event_ when the step has no event the pass may use.
  static constexpr EventId kNoPassEvent = -2;

  /// Checks the tables exactly as Machine<Bb> does (same errors), then sizes the storage.
  CompiledMachine(const Chart<Bb>& chart, Bb& blackboard, Clock& clock, const Options& options)
      : Base(chart, blackboard, clock, options), sample_clock_(chart.timer_count > 0) {
    if (!this->valid_) return;
    this->valid_ = ChartIsValid(chart, blackboard, clock, options);
    if (!this->valid_) return;
    this->SizeConfiguration(chart.state_count);
  }

  /// The generated tables are valid by construction; a table engine checks them anyway, so that a
  /// broken chart reports the very errors (E100/E101) it reports there. The tables are constant
  /// data, so the check runs once per chart, not per instance: hosts that make a new agent per
  /// episode (the Wumpus simulator, one per world) paid about 1 000 instructions per agent step for it.
  static bool ChartIsValid(const Chart<Bb>& chart, Bb& blackboard, Clock& clock, const Options& options) {
    static std::atomic<const Chart<Bb>*> checked{nullptr};
    if (checked.load(std::memory_order_acquire) == &chart) return true;
    if (!Machine<Bb>(chart, blackboard, clock, options).IsValid()) return false;
    checked.store(&chart, std::memory_order_release);
    return true;
  }

  /// Step()'s prologue: false (and *result set) when the step must not run.
  KSE_RT_STEP_INLINE bool BeginCompiledStep(StepResult* result) { return this->BeginRun(result, sample_clock_); }
  /// Before each pass: the event the pass may use (constant during a pass: rule 14).
  KSE_RT_STEP_INLINE void BeginPass() {
    this->event_fired_in_pass_ = false;
    pass_event_ = this->EventAvailable() ? this->current_.id : kNoPassEvent;
  }
  /// Step()'s epilogue.
  KSE_RT_STEP_INLINE StepResult EndCompiledStep() { return this->EndRun(); }

  // The pieces the generated code is written in. Their arguments are the chart's constants, so once
  // inlined each is the few stores or compares it would be if written out.

  /// A state becomes active (rule 10): its flag, its active child slot in `or_parent` (kNoState
  /// when its parent is an AND or it is the root), then the observer.
  KSE_RT_STEP_INLINE void Activate(StateId state, StateId or_parent) {
    this->active_[this->Index(state)] = 1;
    if (or_parent != kNoState) this->active_child_[this->Index(or_parent)] = state;
    if (this->observer_ != nullptr) this->observer_->OnEntered(*this, state);
  }
  /// Activate, then the entry's stamp, which rule 13 compares for this state.
  KSE_RT_STEP_INLINE void ActivateMarked(StateId state, StateId or_parent) {
    Activate(state, or_parent);
    this->entered_[this->Index(state)] = this->stamp_;
  }
  /// A basic state's activity; `region` (its parent) is stamped first when rule 13 compares the
  /// region's stamp (kNoState: nobody does).
  KSE_RT_STEP_INLINE void RunActivity(void (*activity)(Bb&, Engine&), StateId region) {
    if (region != kNoState) this->ran_activity_[this->Index(region)] = this->stamp_;
    activity(*this->bb_, *this);
  }
  /// A state stops being active, after its descendants (Activate's arguments).
  KSE_RT_STEP_INLINE void Deactivate(StateId state, StateId or_parent) {
    this->active_[this->Index(state)] = 0;
    if (or_parent != kNoState) this->active_child_[this->Index(or_parent)] = kNoState;
    if (this->observer_ != nullptr) this->observer_->OnExited(*this, state);
  }
  /// Exits the active child of the OR `region` when that child is a leaf (basic, START or END).
  KSE_RT_STEP_INLINE void DeactivateChild(StateId region) {
    const StateId child = this->active_child_[this->Index(region)];
    if (child != kNoState) Deactivate(child, region);
  }
  /// Rule 15 for the transition `row` (not a segment of a compound one), then the observer: false
  /// when the step's bound stops it.
  KSE_RT_STEP_INLINE bool Fires(TransitionId row) {
    if (!this->MayFire(row)) return false;
    Fired(row);
    return true;
  }
  /// The observer's view of one fired transition or segment.
  KSE_RT_STEP_INLINE void Fired(TransitionId row) {
    if (this->observer_ != nullptr) this->observer_->OnTransition(*this, row);
  }
  /// A deferred event candidate (rule 13) ends the pass; the event waits for the next step.
  KSE_RT_STEP_INLINE bool DeferredEvent() {
    this->DeferEvent();
    return false;
  }
  /// The last segment of a compound transition was found: chain_[0..depth] is the chain, which
  /// rule 13 defers when `deferred`.
  KSE_RT_STEP_INLINE Try Branch(int depth, TransitionId row, bool deferred) {
    chain_[static_cast<std::size_t>(depth)] = row;
    chain_len_ = depth + 1;
    return deferred ? Try::kDeferred : Try::kFire;
  }
  /// A candidate chain was found: whether it fires (false: deferred, the pass ends). An event
  /// candidate (`event`) that fires spends the event, one that is deferred keeps it.
  KSE_RT_STEP_INLINE bool Chosen(Try found, bool event) {
    if (found == Try::kDeferred) {
      if (event) this->DeferEvent();
      return false;
    }
    if (event) this->event_fired_in_pass_ = true;
    return true;
  }

  bool sample_clock_;  // rule 4 needs the step's time only when the chart has timers
  EventId pass_event_ = kNoPassEvent;
  int chain_len_ = 0;
  std::array<TransitionId, kMaxDepth> chain_{};  // the rows of a compound transition about to fire
};

}  // namespace kse::rt
