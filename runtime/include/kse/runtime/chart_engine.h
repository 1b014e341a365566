// ChartEngine<Bb>: what both engines of one chart share: the tables, the blackboard, the configuration store, the step's bounds.
#pragma once

#include <cstdio>
#include <initializer_list>

#include "kse/runtime/chart.h"
#include "kse/runtime/configuration.h"
#include "kse/runtime/engine.h"

// The step's helpers below run once per step or per transition of both engines: inlined always, as
// each was when every engine had its own copy (g++ -O2 stops inlining a helper that two engines
// of one chart call: kse_bench, which runs both, measured +27 instructions per W2 step).
#if defined(__GNUC__)
#define KSE_RT_STEP_INLINE inline __attribute__((always_inline))
#else
#define KSE_RT_STEP_INLINE inline
#endif

namespace kse::rt {

/// The base of the two engines that run a Chart<Bb>: the table engine Machine<Bb> (the reference)
/// and CompiledMachine<Bb> (the base of a generated step). Each writes its own Start(), Stop() and
/// Step() (the table engine interprets the tables, the compiled one is straight-line code); what is
/// the same for both is here, once: the per-state storage (ConfigurationStore), the names and paths
/// the tables give, the test hook's configuration, and the run-to-completion bookkeeping around a
/// step (its prologue and epilogue, the end of a pass, the livelock bound of rule 15, Start's and
/// Stop's checks). All of it is inline and non-virtual; only the Engine API's cold queries are virtual.
template <class Bb>
class ChartEngine : public Engine, protected ConfigurationStore {
 public:
  bool IsActive(StateId state) const override { return valid_ && InRange(state) && active_[Index(state)] != 0; }
  const char* StatePath(StateId state) const override { return InRange(state) ? chart_->states[state].path : "?"; }
  const char* TransitionOrigin(TransitionId t) const override {
    return t >= 0 && t < chart_->transition_count ? chart_->transitions[t].origin : "?";
  }

  Bb& blackboard() { return *bb_; }
  const Bb& blackboard() const { return *bb_; }
  const Chart<Bb>& chart() const { return *chart_; }

 protected:
  /// The engine checks the tables, then calls SizeConfiguration(chart.state_count) when they are valid.
  ChartEngine(const Chart<Bb>& chart, Bb& blackboard, Clock& clock, const Options& options)
      : Engine(chart.name, chart.event_names, chart.event_count, chart.timer_names, chart.timer_count, clock,
               options),
        chart_(&chart),
        bb_(&blackboard),
        max_microsteps_(options.max_microsteps > 0 ? options.max_microsteps
                                                      : 16 + chart.state_count + chart.transition_count) {}

  bool InRange(StateId s) const { return s >= 0 && s < chart_->state_count; }

  /// SetConfigurationForTest's common part (the hook is documented at Machine<Bb>): the
  /// configuration, then running unless the root rests at its END. False, and stopped, when refused.
  bool PlaceConfiguration(std::initializer_list<StateId> leaves) {
    if (!valid_ || in_step_) return false;
    running_ = false;
    finished_ = false;
    if (!SetActiveLeaves(chart_->states, chart_->state_count, leaves)) return false;
    const StateId top = active_child_[0];
    finished_ = top != kNoState && chart_->states[top].kind == Kind::kEnd;
    running_ = !finished_;
    return true;
  }

  /// Start()'s checks: false when it must do nothing (E201 from user code, broken chart, running).
  bool MayStart() {
    if (in_step_) {
      Report(ErrorId::kReentrantStep, "Start() called from a guard, action or activity");
      return false;
    }
    return valid_ && !running_;
  }
  /// Stop()'s checks: false when it must do nothing.
  bool MayStop() {
    if (in_step_) {
      Report(ErrorId::kReentrantStep, "Stop() called from a guard, action or activity");
      return false;
    }
    return valid_;
  }
  /// Start(), after the previous run's states have exited: a fresh run at the clock's time.
  void Started() {
    ResetTimers();
    finished_ = false;
    running_ = true;
    SampleClock();
  }
  /// Stop(), after every state has exited.
  void Stopped() {
    running_ = false;
    finished_ = false;
    ResetServices();
  }
  /// The root's END was entered.
  KSE_RT_STEP_INLINE void Finish() {
    finished_ = true;
    running_ = false;
  }

  /// Step()'s prologue: false (and *result set) when the step must not run; else the step's clock
  /// (when `sample_clock`), event and timers, with nothing fired yet.
  KSE_RT_STEP_INLINE bool BeginRun(StepResult* result, bool sample_clock) {
    if (in_step_ || !running_) return RefuseStep(result);
    in_step_ = true;
    BeginStep(sample_clock);
    fired_ = 0;
    livelock_ = false;
    return true;
  }
  /// Step()'s epilogue: settles the event and says what the step did.
  KSE_RT_STEP_INLINE StepResult EndRun() {
    EndStep();
    in_step_ = false;
    StepResult result;
    result.fired = fired_;
    if (livelock_) {
      result.status = StepStatus::kError;
    } else if (finished_) {
      result.status = StepStatus::kFinished;
    } else {
      result.status = fired_ > 0 ? StepStatus::kProgressed : StepStatus::kIdle;
    }
    return result;
  }
  /// After each pass: true when another pass must run (the event is spent once a pass used it: rule 14).
  KSE_RT_STEP_INLINE bool EndPass(bool progressed) {
    if (event_fired_in_pass_) event_state_ = EventState::kSpent;
    return !livelock_ && progressed && running_;
  }
  /// An event-phase candidate was deferred (rule 13): the event stays for the next step.
  KSE_RT_STEP_INLINE void DeferEvent() {
    if (event_state_ == EventState::kCurrent) event_state_ = EventState::kDeferred;
  }
  /// Rule 15: false (E200 reported, the step ends) when the step already fired its bound;
  /// `first` is the first row of the (compound) transition about to fire.
  KSE_RT_STEP_INLINE bool MayFire(TransitionId first) {
    if (fired_ < max_microsteps_) {
      ++fired_;
      return true;
    }
    ReportLivelock(first);
    return false;
  }
  /// MayFire's cold half: the step ends with E200 (`first` as for MayFire).
  void ReportLivelock(TransitionId first) {
    livelock_ = true;
    const char* origin = chart_->transitions[first].origin;
    char what[160];
    std::snprintf(what, sizeof what, "more than %d transitions in one step (last tried: %s)", max_microsteps_,
                  origin != nullptr ? origin : "?");
    Report(ErrorId::kLivelock, what);
  }

  /// BeginRun's cold half: a step from user code (E201), or one while not running.
  bool RefuseStep(StepResult* result) {
    if (in_step_) {
      Report(ErrorId::kReentrantStep, "Step() called from a guard, action or activity");
      result->status = StepStatus::kError;
    } else {
      result->status = finished_ ? StepStatus::kFinished : StepStatus::kNotRunning;
    }
    return false;
  }

  int CollectActiveLeaves(StateId* out, int capacity) const override {
    if (!valid_ || active_[0] == 0) return 0;
    return CollectLeaves(chart_->states, 0, out, 0, capacity);
  }
  int StateCount() const override { return chart_->state_count; }
  void ClearActivityMarks() override { ClearStamps(); }

  const Chart<Bb>* chart_;
  Bb* bb_;
  int max_microsteps_;
  int fired_ = 0;                     // transitions fired in this step (a compound one counts once)
  bool livelock_ = false;             // the step hit max_microsteps_ (E200)
  bool event_fired_in_pass_ = false;  // this pass fired an event transition: the event is spent
};

}  // namespace kse::rt
