// The chart-independent half of a machine: lifecycle API, timers, event queue, messages, errors, tracing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kse/runtime/arithmetic.h"
#include "kse/runtime/chart.h"
#include "kse/runtime/clock.h"
#include "kse/runtime/error.h"
#include "kse/runtime/event.h"
#include "kse/runtime/observer.h"

namespace kse::rt {

class MessageHub;

/// Construction-time settings of a machine.
struct Options {
  int queue_capacity = 16;  // events the queue holds (external Post + internal Raise)
  int max_microsteps = 0;   // transitions one step may fire; 0 = 16 + state_count + transition_count
                            // (a safety net: the deferral rule already caps a step at state_count)
};

enum class StepStatus : std::uint8_t {
  kIdle,        // running; nothing fired
  kProgressed,  // running; at least one transition fired
  kFinished,    // the root reached its END (in this step or before); nothing more will happen
  kNotRunning,  // Start() was not called, or Stop() was
  kError,       // livelock or a reentrant call; OnError was told
};

struct StepResult {
  StepStatus status = StepStatus::kNotRunning;
  int fired = 0;  // transitions fired in this step (a compound transition counts once)
};

/// A running statechart instance as the host, the generated code and the tools see it.
/// Not thread-safe: one thread steps it (ThreadedRunner adds the lock when you want a thread).
class Engine {
 public:
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;
  virtual ~Engine();

  // ---- lifecycle (host) ----
  /// Enters the root and its START; no transition fires until the first Step().
  virtual void Start() = 0;
  /// Exits every active state (inner to outer), disarms the timers and clears the queue.
  virtual void Stop() = 0;
  /// One synchronous, deterministic step; see docs/semantics.md.
  virtual StepResult Step() = 0;
  /// Started, not stopped, and the root has not reached its END.
  bool IsRunning() const { return running_; }
  /// The root reached its END.
  bool IsFinished() const { return finished_; }
  /// False when the chart failed its checks at construction (OnError said why); Start() then does nothing.
  bool IsValid() const { return valid_; }

  /// The readable paths of the active leaf states, in model order.
  std::vector<std::string> ActiveConfiguration() const;
  /// ActiveConfiguration() joined with ", ".
  std::string ConfigurationText() const;
  virtual bool IsActive(StateId state) const = 0;

  // ---- events (host and generated code) ----
  /// Queues an external event for a later step. False (and OnError) if full or unknown.
  bool Post(EventId event, const Payload& payload = {});
  /// Queues an internal event (`raise` in an action); same queue and rules as Post.
  bool Raise(EventId event, const Payload& payload = {}) { return Post(event, payload); }
  /// The event this step took from the queue (id kNoEvent when none); actions read its payload.
  const Event& CurrentEvent() const { return current_; }
  int QueuedEvents() const { return queue_size_; }

  // ---- timers (generated code) ----
  /// ASEME `TimeoutAction.t.ms`: timer t expires ms after the current step's time.
  void TimeoutAction(TimerId timer, std::int64_t ms);
  /// ASEME `TimeoutCheck(t)`: true from expiry until t is re-armed; false while never armed.
  bool TimeoutCheck(TimerId timer) const;
  /// The time of the current (or last) step.
  std::int64_t NowMs() const { return now_; }

  // ---- arithmetic (generated code) ----
  /// A divisor that is not a constant: `a / k.Divisor(b)` and `a % k.Divisor(b)` divide as C++
  /// does, but an integer division by zero (E600) or of the lowest value by -1 (E601) is reported
  /// and has a defined result instead of raising SIGFPE (arithmetic.h, docs/semantics.md).
  template <typename T>
  CheckedDivisor<T> Divisor(T value) const {
    return CheckedDivisor<T>{value, this};
  }

  // ---- messages ----
  /// Sends P(self role, receiver, content) through the hub this engine joined (delivered by
  /// MessageHub::Deliver, as event `event` with the payload's sender/receiver set).
  bool Send(RoleId receiver, EventId event, const Payload& content = {});
  RoleId Role() const { return role_; }
  /// The id of the event called `name`, or kNoEvent.
  EventId FindEvent(const char* name) const;

  // ---- names and tracing ----
  const char* Name() const { return name_; }
  virtual const char* StatePath(StateId state) const = 0;
  virtual const char* TransitionOrigin(TransitionId transition) const = 0;
  const char* EventName(EventId event) const;
  const char* TimerName(TimerId timer) const;
  /// nullptr detaches. The observer must outlive the engine or be detached first.
  void SetObserver(Observer* observer) { observer_ = observer; }
  /// This engine's error handler (nullptr: the process-wide one).
  void SetErrorHandler(ErrorHandler handler, void* user) {
    error_handler_ = handler;
    error_user_ = user;
  }
  /// Steps taken since construction.
  std::int64_t StepCount() const { return steps_; }
  /// Bytes this engine allocated at construction (its per-state, timer and queue storage).
  virtual std::size_t HeapBytes() const = 0;

 protected:
  Engine(const char* name, const char* const* event_names, int event_count, const char* const* timer_names,
         int timer_count, Clock& clock, const Options& options);

  struct TimerSlot {
    std::int64_t expiry = 0;
    bool armed = false;
    bool notified = false;
  };
  enum class EventState : std::uint8_t { kNone, kCurrent, kSpent, kDeferred };

  void Report(ErrorId id, const char* what) const;
  friend void ReportArithmeticError(const Engine& engine, ErrorId id);
  /// Reads the clock (reporting time going backwards), takes the next event, notifies timers.
  /// `sample_clock` false (a compiled chart without timers, where nothing reads the time) keeps
  /// NowMs() at the time of Start(). Inline: it runs once per step of every machine.
  void BeginStep(bool sample_clock = true) {
    ++steps_;
    if (++stamp_ == 0) {  // wrapped after 2^32 steps: forget the old marks
      ClearActivityMarks();
      stamp_ = 1;
    }
    if (sample_clock) SampleClock();
    if (!timers_.empty()) NotifyExpiredTimers();
    if (event_preloaded_) {  // Dispatch() put the event in current_: the queue was empty
      event_preloaded_ = false;
      event_state_ = EventState::kCurrent;
    } else if (queue_size_ > 0) {
      current_ = queue_[static_cast<std::size_t>(queue_head_)];
      if (++queue_head_ > queue_capacity_) queue_head_ = 0;
      --queue_size_;
      event_state_ = EventState::kCurrent;
    } else {
      current_.id = kNoEvent;
      current_.payload = Payload{};
      event_state_ = EventState::kNone;
    }
  }
  /// Settles the step's event: consumed, requeued at the head (deferred) or discarded.
  void EndStep() {
    if (event_state_ != EventState::kNone) SettleEvent();
  }
  void NotifyExpiredTimers();
  void SettleEvent();
  /// Dispatch()'s fast path: when the queue is empty and a step may run, Post(event) + Step() is
  /// the step taking `event` at once, so the event goes to current_ without the ring. False when
  /// the caller must Post() and Step() instead (queue not empty, not running, in a step, bad id).
  bool PreloadEvent(EventId event, const Payload& payload) {
    if (queue_size_ != 0 || !running_ || in_step_ || event < 0 || event >= event_count_) return false;
    current_.id = event;
    current_.payload = payload;
    event_preloaded_ = true;
    return true;
  }
  /// Disarms the timers, clears the queue and the current event.
  void ResetServices();
  void ResetTimers();
  /// Reads the clock into now_; time going backwards is reported and ignored.
  void SampleClock();
  /// The step's event can still trigger transitions.
  bool EventAvailable() const {
    return event_state_ == EventState::kCurrent || event_state_ == EventState::kDeferred;
  }
  /// Writes the active leaf states, in model order, to out[0..capacity); returns how many.
  virtual int CollectActiveLeaves(StateId* out, int capacity) const = 0;
  virtual int StateCount() const = 0;
  /// Forgets which regions ran an activity (when the step stamp wraps around).
  virtual void ClearActivityMarks() = 0;
  std::size_t ServiceHeapBytes() const;

  const char* name_;
  const char* const* event_names_;
  const char* const* timer_names_;
  int event_count_;
  int timer_count_;
  Clock* clock_;
  Observer* observer_ = nullptr;
  ErrorHandler error_handler_ = nullptr;
  void* error_user_ = nullptr;
  MessageHub* hub_ = nullptr;
  RoleId role_ = kNoRole;
  bool valid_ = true;
  bool running_ = false;
  bool finished_ = false;
  bool in_step_ = false;
  bool event_preloaded_ = false;  // PreloadEvent() filled current_ for the next BeginStep()
  EventState event_state_ = EventState::kNone;
  std::int64_t now_ = 0;
  std::int64_t steps_ = 0;
  std::uint32_t stamp_ = 0;  // current step's number for "ran an activity this step" marks
  Event current_;
  std::vector<TimerSlot> timers_;
  std::vector<Event> queue_;  // ring buffer, capacity + 1 slots (room to requeue a deferred event)
  int queue_capacity_;
  int queue_head_ = 0;
  int queue_size_ = 0;

  friend class MessageHub;
};

}  // namespace kse::rt
