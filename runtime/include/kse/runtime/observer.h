// The tracing hook: state entered/exited, transition taken, event consumed, timer fired.
#pragma once

#include "kse/runtime/chart.h"
#include "kse/runtime/event.h"

namespace kse::rt {

class Engine;

/// What became of the event a step took from the queue.
enum class EventFate : std::uint8_t {
  kConsumed,   // it triggered at least one transition
  kDiscarded,  // nothing was enabled for it
  kDeferred,   // its transition waited for the next step (one activity per region); it stays queued
};

/// Override what you need; every default does nothing. The engine calls it only when one is set
/// (one null-pointer test per notification point), so an engine without an observer pays one
/// predictable branch, and no virtual call.
class Observer {
 public:
  virtual ~Observer();
  virtual void OnEntered(const Engine& engine, StateId state);
  virtual void OnExited(const Engine& engine, StateId state);
  /// One call per segment of a compound transition, before its action runs.
  virtual void OnTransition(const Engine& engine, TransitionId transition);
  virtual void OnEvent(const Engine& engine, const Event& event, EventFate fate);
  virtual void OnTimerFired(const Engine& engine, TimerId timer);
};

}  // namespace kse::rt
