// The static tables that describe one statechart to the engine; a generator emits exactly these.
//
// How a generator fills the tables (one behavior, blackboard type `Bb`):
//
//  * States: one `State<Bb>` row per model state. Row 0 is the root (an OR state whose parent is
//    kNoState). Ids are row indices. `parent` is the enclosing state; the children of a state are
//    the chain first_child -> next_sibling -> ... in template order (START first for an OR, the
//    regions in model order for an AND). Every OR has exactly one START child and at most one END;
//    the children of an AND are ORs (its regions); START/END/CONDITION/BASIC have no children.
//    `first_transition`/`transition_count` give the rows of the transition table whose source is
//    this state: emit the transitions grouped by source, in model (creation) order inside a group.
//    `activity` is the basic state's activity (nullptr for none, and for every non-basic state).
//    `path` is the readable unique path printed in the active configuration, e.g.
//    "wumpie/(Play|NoPlay)+/(Play|NoPlay)/Play/percept".
//  * Transitions: one `Transition<Bb>` row per model transition: source, target, the event id that
//    triggers it (kNoEvent for an eventless one), the guard (nullptr = unguarded), the action
//    (nullptr = none), and `origin`, a free text for traces (e.g. "wumpie.kse.yaml:14 0.1TO0.2").
//    A transition into a CONDITION is the first segment of a compound transition; the CONDITION's
//    own rows are its branches.
//  * Events and timers: dense ids 0..n-1 with a name table each. Timers are the ASEME
//    `TimeoutAction.NAME.MS` / `TimeoutCheck(NAME)` names; a guard calls `k.TimeoutCheck(kTimerX)`
//    and an action `k.TimeoutAction(kTimerX, 250)`.
//  * Guards, actions and activities are plain functions over the blackboard; the engine passes
//    itself as the second argument for timers, events and messages:
//
//      bool G_x_loop(Bb& bb, const kse::rt::Engine& k) { return k.TimeoutCheck(kTimerT) && bb.go; }
//      void A_x_loop(Bb& bb, kse::rt::Engine& k) { k.TimeoutAction(kTimerT, 250); bb.n = bb.n + 1; }
//      void Act_percept(Bb& bb, kse::rt::Engine& k);   // the activity, called once per entry
//
//    A guard gets a const Engine: it can read timers, the time and the current event, not change
//    anything (misuse does not compile).
//
// The tables are constant data (constexpr where the functions are); the engine never writes them,
// so any number of machines can share one chart. The engine checks them once, at construction.
#pragma once

#include <cstdint>

namespace kse::rt {

class Engine;

using StateId = std::int16_t;
using TransitionId = std::int16_t;
using EventId = std::int16_t;
using TimerId = std::int16_t;

inline constexpr StateId kNoState = -1;
inline constexpr EventId kNoEvent = -1;

/// Deepest nesting of states the engine supports (root at depth 0).
inline constexpr int kMaxDepth = 16;

enum class Kind : std::uint8_t { kOr, kAnd, kBasic, kStart, kEnd, kCondition };

/// "or", "and", "basic", "start", "end", "condition".
const char* KindName(Kind kind);

template <class Bb>
using Guard = bool (*)(Bb& bb, const Engine& k);
template <class Bb>
using Action = void (*)(Bb& bb, Engine& k);
template <class Bb>
using Activity = void (*)(Bb& bb, Engine& k);

/// One row per state; see the file comment.
template <class Bb>
struct State {
  Kind kind;
  StateId parent;
  StateId first_child;
  StateId next_sibling;
  TransitionId first_transition;
  std::int16_t transition_count;
  Activity<Bb> activity;
  const char* path;
};

/// One row per transition; see the file comment.
template <class Bb>
struct Transition {
  StateId source;
  StateId target;
  EventId event;
  Guard<Bb> guard;
  Action<Bb> action;
  const char* origin;
};

/// A whole behavior: the tables and their sizes.
template <class Bb>
struct Chart {
  const char* name;
  const State<Bb>* states;
  int state_count;
  const Transition<Bb>* transitions;
  int transition_count;
  const char* const* event_names;  // may be nullptr when event_count == 0
  int event_count;
  const char* const* timer_names;  // may be nullptr when timer_count == 0
  int timer_count;
};

}  // namespace kse::rt
