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
//  * The step plan (docs/semantics.md, rules 6-13), decided once per chart by the generator's
//    step-plan pass (src/transform/step_plan.h) and executed by the engine, which derives none of it:
//    - per state: `start` (an OR's START, else kNoState); `event_candidates`: the state's
//      candidates are the rows candidates[first_transition .. first_transition + transition_count)
//      of the chart's `candidates` array, a permutation of its own transition rows in rule-8 order,
//      the first `event_candidates` of them waiting for an event, the rest eventless (a
//      CONDITION: 0, all its rows are branches in rule-8 order); `completion_count` and
//      `completion_first`: rule 7, -1 if it never completes, 0 if it always has (basic, START),
//      else the OR states at lists[completion_first ..] that must rest at their END (an OR: itself;
//      an AND: its regions); `ready_weight` and `ready_and` as StatePlan::ready_weight/ready_and.
//    - per transition: `exit`, the active state it exits with its active descendants (kNoState
//      out of a CONDITION); at lists[list_first ..] first the `path_count` states of its explicit
//      entry path outer to inner (rule 13(b) defers it if one was entered in this step), then the
//      `entry_count` states it enters, in order (the path, an AND's other regions by default, the
//      target's default entry); `activity_region`, a basic target's parent (rule 13(a)), else
//      kNoState; `into_condition`: its target is a CONDITION whose branches continue the chain.
//    - `lists` is one shared array of state ids for the paths, entries and completions.
//
// The tables are constant data (constexpr where the functions are); the engine never writes them,
// so any number of machines can share one chart. The engine checks them once, at construction
// (bounds and structure, E100/E101), and never recomputes them.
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
  StateId start;                   // the step plan: see the file comment
  std::int16_t event_candidates;   // the step plan
  Activity<Bb> activity;
  std::int32_t completion_first;   // the step plan (rule 7) ...
  std::int16_t completion_count;
  std::int8_t ready_weight;
  bool ready_and;                  // ... to here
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
  StateId exit;  // the step plan (rule 10, 13), to `origin`
  std::int32_t list_first;
  std::int16_t path_count;
  std::int16_t entry_count;
  StateId activity_region;
  bool into_condition;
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
  const TransitionId* candidates;  // transition_count rows: each state's candidates (the step plan)
  const StateId* lists;            // the plan's paths, entries and completions
  int list_count;
};

}  // namespace kse::rt
