// The template definitions of Machine<Bb>: checking the tables and their step plan, then executing it.
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <initializer_list>
#include <vector>

#include "kse/runtime/machine.h"

namespace kse::rt {

template <class Bb>
Machine<Bb>::Machine(const Chart<Bb>& chart, Bb& blackboard, Clock& clock, const Options& options)
    : Base(chart, blackboard, clock, options) {
  if (!valid_) return;
  valid_ = Validate() && ValidatePlan();
  if (!valid_) return;
  this->SizeConfiguration(chart.state_count);
}

template <class Bb>
bool Machine<Bb>::Fail(ErrorId id, const char* format, int a, int b) {
  char what[160];
  std::snprintf(what, sizeof what, format, a, b);
  Report(id, what);
  return false;
}

template <class Bb>
bool Machine<Bb>::Validate() {
  const Chart<Bb>& c = *chart_;
  if (c.state_count < 1 || c.state_count > 32767 || c.states == nullptr)
    return Fail(ErrorId::kChartInvalid, "state_count %d: need 1..32767 states", c.state_count);
  if (c.transition_count < 0 || c.transition_count > 32767 || (c.transition_count > 0 && c.transitions == nullptr))
    return Fail(ErrorId::kChartInvalid, "transition_count %d: need 0..32767 transitions", c.transition_count);
  if (c.states[0].parent != kNoState || c.states[0].kind != Kind::kOr)
    return Fail(ErrorId::kChartInvalid, "state %d: the root must be an OR state without a parent", 0);
  for (int i = 1; i < c.state_count; ++i) {
    const StateId p = c.states[i].parent;
    if (p < 0 || p >= c.state_count || p == i)
      return Fail(ErrorId::kChartInvalid, "state %d: parent %d out of range", i, p);
  }
  std::vector<int> chained(Index(static_cast<StateId>(c.state_count)), 0);
  int covered = 0;
  for (int i = 0; i < c.state_count; ++i) {
    const State<Bb>& s = c.states[i];
    if (s.path == nullptr) return Fail(ErrorId::kChartInvalid, "state %d: path is null", i);
    int depth = 0;
    for (StateId p = s.parent; p != kNoState; p = c.states[p].parent) {
      if (++depth >= kMaxDepth) return Fail(ErrorId::kChartTooDeep, "state %d: nested deeper than %d", i, kMaxDepth);
    }
    int starts = 0, ends = 0, children = 0;
    for (StateId ch = s.first_child; ch != kNoState; ch = c.states[ch].next_sibling) {
      if (ch < 0 || ch >= c.state_count || c.states[ch].parent != i || ++chained[Index(ch)] > 1)
        return Fail(ErrorId::kChartInvalid, "state %d: child chain reaches %d, not a child of it", i, ch);
      ++children;
      const Kind k = c.states[ch].kind;
      starts += k == Kind::kStart;
      ends += k == Kind::kEnd;
      if (s.kind == Kind::kAnd && k != Kind::kOr)
        return Fail(ErrorId::kChartInvalid, "state %d: AND child %d is not an OR state", i, ch);
    }
    if (s.kind == Kind::kOr && (starts != 1 || ends > 1))
      return Fail(ErrorId::kChartInvalid, "state %d: an OR needs one START and at most one END (has %d START)", i,
                  starts);
    if (s.kind == Kind::kAnd && children == 0)
      return Fail(ErrorId::kChartInvalid, "state %d: an AND needs at least one region", i);
    if (s.kind != Kind::kOr && s.kind != Kind::kAnd && children != 0)
      return Fail(ErrorId::kChartInvalid, "state %d: only OR and AND states have children", i);
    if (s.activity != nullptr && s.kind != Kind::kBasic)
      return Fail(ErrorId::kChartInvalid, "state %d: only basic states have an activity", i);
    if (s.transition_count < 0 || (s.transition_count > 0 && (s.first_transition < 0 ||
                                                             s.first_transition + s.transition_count > c.transition_count)))
      return Fail(ErrorId::kChartInvalid, "state %d: transition rows out of range (first %d)", i, s.first_transition);
    for (int t = 0; t < s.transition_count; ++t) {
      if (c.transitions[s.first_transition + t].source != i)
        return Fail(ErrorId::kChartInvalid, "transition %d: listed under state %d, which is not its source",
                    s.first_transition + t, i);
    }
    covered += s.transition_count;
  }
  for (int i = 1; i < c.state_count; ++i) {
    if (chained[Index(static_cast<StateId>(i))] != 1)
      return Fail(ErrorId::kChartInvalid, "state %d: missing from its parent %d's child chain", i, c.states[i].parent);
  }
  if (covered != c.transition_count)
    return Fail(ErrorId::kChartInvalid, "%d transition rows are not listed under their source state",
                c.transition_count - covered);
  for (int i = 0; i < c.transition_count; ++i) {
    const Transition<Bb>& t = c.transitions[i];
    if (t.source <= 0 || t.source >= c.state_count || t.target <= 0 || t.target >= c.state_count)
      return Fail(ErrorId::kChartInvalid, "transition %d: source or target out of range, or the root", i);
    if (c.states[t.target].kind == Kind::kStart) return Fail(ErrorId::kChartInvalid, "transition %d: targets a START", i);
    if (c.states[t.source].kind == Kind::kEnd) return Fail(ErrorId::kChartInvalid, "transition %d: leaves an END", i);
    if (t.event != kNoEvent && (t.event < 0 || t.event >= c.event_count))
      return Fail(ErrorId::kChartInvalid, "transition %d: event id %d out of range", i, t.event);
  }
  return true;
}

template <class Bb>
bool Machine<Bb>::ValidatePlan() {
  // The step plan is checked, not derived again: every id and range is in bounds and means what
  // the engine will use it for, so a broken table cannot make the step read outside the chart.
  const Chart<Bb>& c = *chart_;
  if (c.transition_count > 0 && c.candidates == nullptr)
    return Fail(ErrorId::kChartInvalid, "candidates is null with %d transitions", c.transition_count);
  if (c.list_count < 0 || (c.list_count > 0 && c.lists == nullptr))
    return Fail(ErrorId::kChartInvalid, "list_count %d: the plan's lists are missing", c.list_count);
  for (int i = 0; i < c.list_count; ++i) {
    if (c.lists[i] < 0 || c.lists[i] >= c.state_count)
      return Fail(ErrorId::kChartInvalid, "plan list %d: state %d out of range", i, c.lists[i]);
  }
  const auto in_lists = [&c](std::int32_t first, int count) {
    return first >= 0 && count >= 0 && first <= c.list_count && count <= c.list_count - first;
  };
  std::vector<int> seen(Index(static_cast<StateId>(c.transition_count)), 0);
  for (int i = 0; i < c.state_count; ++i) {
    const State<Bb>& s = c.states[i];
    for (int k = s.first_transition; k < s.first_transition + s.transition_count; ++k) {
      const TransitionId id = c.candidates[k];
      if (id < 0 || id >= c.transition_count || c.transitions[id].source != i || ++seen[Index(id)] > 1)
        return Fail(ErrorId::kChartInvalid, "state %d: candidate %d is not one of its own rows", i, id);
      const bool waits = k < s.first_transition + s.event_candidates;
      if (s.kind != Kind::kCondition && waits != (c.transitions[id].event != kNoEvent))
        return Fail(ErrorId::kChartInvalid, "state %d: candidate %d is in the wrong (event/eventless) group", i, id);
    }
    if (s.event_candidates < 0 || s.event_candidates > s.transition_count ||
        (s.kind == Kind::kCondition && s.event_candidates != 0))
      return Fail(ErrorId::kChartInvalid, "state %d: event_candidates %d out of range", i, s.event_candidates);
    const bool has_start = s.start >= 0 && s.start < c.state_count && c.states[s.start].parent == i &&
                           c.states[s.start].kind == Kind::kStart;
    if (s.kind == Kind::kOr ? !has_start : s.start != kNoState)
      return Fail(ErrorId::kChartInvalid, "state %d: start %d is not its START child", i, s.start);
    if (s.completion_count < -1 || (s.completion_count > 0 && !in_lists(s.completion_first, s.completion_count)))
      return Fail(ErrorId::kChartInvalid, "state %d: completion range out of bounds (first %d)", i, s.completion_first);
    for (int k = 0; k < s.completion_count; ++k) {
      if (c.states[c.lists[s.completion_first + k]].kind != Kind::kOr)
        return Fail(ErrorId::kChartInvalid, "state %d: its completion test names %d, not an OR", i,
                    c.lists[s.completion_first + k]);
    }
    if (s.ready_weight < 0 || s.ready_weight > 1 || (s.ready_and && (s.kind != Kind::kEnd || s.parent == 0)))
      return Fail(ErrorId::kChartInvalid, "state %d: ready_weight %d or ready_and out of range", i, s.ready_weight);
  }
  for (int i = 0; i < c.transition_count; ++i) {
    const Transition<Bb>& t = c.transitions[i];
    if (t.exit != kNoState && (t.exit <= 0 || t.exit >= c.state_count))
      return Fail(ErrorId::kChartInvalid, "transition %d: exit %d out of range", i, t.exit);
    if (t.path_count > kMaxDepth || !in_lists(t.list_first, t.path_count) ||
        !in_lists(t.list_first + t.path_count, t.entry_count))
      return Fail(ErrorId::kChartInvalid, "transition %d: entry ranges out of bounds (first %d)", i, t.list_first);
    if (t.activity_region != kNoState && (t.activity_region < 0 || t.activity_region >= c.state_count))
      return Fail(ErrorId::kChartInvalid, "transition %d: activity region %d out of range", i, t.activity_region);
    if (t.into_condition != (c.states[t.target].kind == Kind::kCondition))
      return Fail(ErrorId::kChartInvalid, "transition %d: into_condition disagrees with its target %d", i, t.target);
  }
  return true;
}

template <class Bb>
void Machine<Bb>::Start() {
  if (!MayStart()) return;
  if (active_[0] != 0) ExitState(0);  // a finished run still shows root/END
  Started();
  EnterState(0);
  EnterState(S(0).start);
}

template <class Bb>
void Machine<Bb>::Stop() {
  if (!MayStop()) return;
  if (active_[0] != 0) ExitState(0);
  Stopped();
}

template <class Bb>
StepResult Machine<Bb>::Step() {
  StepResult result;
  if (!BeginRun(&result, true)) return result;
  // A pass without an event and without an active completed state that has eventless
  // transitions tries no candidate and fires nothing (rule 6's last pass): skip it.
  while (ready_ != 0 || EventAvailable()) {
    event_fired_in_pass_ = false;
    if (!EndPass(PassRegion(0))) break;
  }
  return EndRun();
}

template <class Bb>
bool Machine<Bb>::PassRegion(StateId region) {
  // Rule 6 in one loop down a chain of OR states (recursion only into an AND's regions): the
  // event phase of each level's active child, outer to inner; then the eventless phase of each
  // completed one, inner to outer. A level whose event transition is deferred stops the descent
  // and skips its own eventless phase; the levels above still try theirs.
  std::array<StateId, kMaxDepth> down;
  int n = 0;
  for (StateId r = region;;) {
    const StateId c = active_child_[Index(r)];
    if (c == kNoState) break;
    const State<Bb>& cs = S(c);
    if (cs.event_candidates != 0 && EventAvailable()) {
      const Try t = TryRange(cs.first_transition, cs.event_candidates, Phase::kEvent, 0);
      if (t == Try::kFire) {
        event_fired_in_pass_ = true;
        FireChain();
        return true;
      }
      if (t == Try::kDeferred) {
        DeferEvent();
        break;
      }
    }
    down[Index(static_cast<StateId>(n++))] = c;
    if (cs.kind == Kind::kOr) {
      r = c;
      continue;
    }
    if (cs.kind == Kind::kAnd) {
      bool any = false;
      for (StateId sub = cs.first_child; sub != kNoState; sub = S(sub).next_sibling) {
        if (PassRegion(sub)) any = true;
        if (livelock_ || active_[Index(c)] == 0) return true;
      }
      if (any) return true;
    }
    break;
  }
  while (n > 0) {
    const StateId c = down[Index(static_cast<StateId>(--n))];
    const State<Bb>& cs = S(c);
    const int eventless = cs.transition_count - cs.event_candidates;
    if (eventless != 0 && Completed(c) &&
        TryRange(cs.first_transition + cs.event_candidates, eventless, Phase::kEventless, 0) == Try::kFire) {
      FireChain();
      return true;
    }
  }
  return false;
}

template <class Bb>
typename Machine<Bb>::Try Machine<Bb>::TryRange(int first, int count, Phase phase, int depth) {
  for (int k = first; k < first + count; ++k) {
    const TransitionId id = chart_->candidates[k];
    const EventId e = T(id).event;
    // The event phase holds only event rows, the eventless phase only eventless ones; a branch
    // with an event needs the step's event.
    if (phase == Phase::kEvent) {
      if (e != current_.id) continue;
    } else if (phase == Phase::kBranch && e != kNoEvent && (!EventAvailable() || e != current_.id)) {
      continue;
    }
    const Try r = TryOne(id, depth);
    if (r != Try::kNo) return r;
  }
  return Try::kNo;
}

template <class Bb>
typename Machine<Bb>::Try Machine<Bb>::TryOne(TransitionId id, int depth) {
  const Transition<Bb>& t = T(id);
  if (t.guard != nullptr && !t.guard(*bb_, *this)) return Try::kNo;
  chain_[Index(static_cast<StateId>(depth))] = id;
  if (t.into_condition) {
    if (depth + 1 >= kMaxDepth) return Try::kNo;  // a chain of conditions longer than any template makes
    const State<Bb>& branches = S(t.target);
    return TryRange(branches.first_transition, branches.transition_count, Phase::kBranch, depth + 1);
  }
  chain_len_ = depth + 1;
  if (t.activity_region != kNoState && ran_activity_[Index(t.activity_region)] == stamp_) return Try::kDeferred;
  return EntersStateTwice() ? Try::kDeferred : Try::kFire;
}

template <class Bb>
bool Machine<Bb>::EntersStateTwice() const {
  for (int k = 0; k < chain_len_; ++k) {
    const Transition<Bb>& t = T(chain_[Index(static_cast<StateId>(k))]);
    const StateId* path = Path(t);
    for (int i = 0; i < t.path_count; ++i) {
      if (entered_[Index(path[i])] == stamp_) return true;
    }
  }
  return false;
}

template <class Bb>
bool Machine<Bb>::Completed(StateId state) const {
  // Rule 7 as the plan states it: never, always, or when each listed OR rests at its END.
  const State<Bb>& s = S(state);
  const StateId* ors = chart_->lists + s.completion_first;
  for (int i = 0; i < s.completion_count; ++i) {
    const StateId c = active_child_[Index(ors[i])];
    if (c == kNoState || S(c).kind != Kind::kEnd) return false;
  }
  return s.completion_count >= 0;
}

template <class Bb>
void Machine<Bb>::FireChain() {
  // MayFire without its argument on the hot path: the row is looked up only for the error.
  if (fired_ >= max_microsteps_) return ReportLivelock(chain_[0]);
  ++fired_;
  // chain_ stays as it is while the segments fire: only a pass's candidate search writes it, and
  // actions and activities cannot start one (Step from user code is E201).
  const int len = chain_len_;
  for (int k = 0; k < len; ++k) {
    const TransitionId id = chain_[Index(static_cast<StateId>(k))];
    const Transition<Bb>& t = T(id);
    if (observer_ != nullptr) observer_->OnTransition(*this, id);
    if (t.exit != kNoState && active_[Index(t.exit)] != 0) ExitState(t.exit);
    if (t.action != nullptr) t.action(*bb_, *this);
    // The plan's entries in order; one already active (a later segment of a compound transition
    // re-entering the first one's states) is not entered again.
    const StateId* entries = Entries(t);
    for (int i = 0; i < t.entry_count; ++i) {
      if (active_[Index(entries[i])] == 0) EnterState(entries[i]);
    }
    if (!running_) return;  // the root reached its END
  }
}

template <class Bb>
void Machine<Bb>::EnterState(StateId state) {
  const State<Bb>& s = S(state);
  active_[Index(state)] = 1;
  entered_[Index(state)] = stamp_;
  if (s.parent != kNoState && S(s.parent).kind == Kind::kOr) active_child_[Index(s.parent)] = state;
  // ready_: an entered basic or START has completed; an entered END completes its OR (which was
  // not complete: its previous child has exited), and maybe the AND of which that OR is a region.
  // An entered OR or AND has no active child yet, so it has not completed.
  ready_ = static_cast<std::int16_t>(ready_ + s.ready_weight);
  if (s.ready_and && Completed(S(s.parent).parent)) ++ready_;
  if (observer_ != nullptr) observer_->OnEntered(*this, state);
  if (s.kind == Kind::kBasic) {
    ran_activity_[Index(s.parent)] = stamp_;
    if (s.activity != nullptr) s.activity(*bb_, *this);
  } else if (s.kind == Kind::kEnd && s.parent == 0) {
    Finish();
  }
}

template <class Bb>
void Machine<Bb>::ExitState(StateId state) {
  const State<Bb>& s = S(state);
  if (s.kind == Kind::kOr) {
    const StateId c = active_child_[Index(state)];
    if (c != kNoState) ExitState(c);
  } else if (s.kind == Kind::kAnd) {
    ExitChildrenReverse(s.first_child);
  }
  // ready_, the mirror of EnterState: an exiting OR or AND has no active child left (not complete).
  ready_ = static_cast<std::int16_t>(ready_ - s.ready_weight);
  if (s.ready_and && Completed(S(s.parent).parent)) --ready_;
  active_[Index(state)] = 0;
  if (s.parent != kNoState && S(s.parent).kind == Kind::kOr) active_child_[Index(s.parent)] = kNoState;
  if (observer_ != nullptr) observer_->OnExited(*this, state);
}

template <class Bb>
void Machine<Bb>::ExitChildrenReverse(StateId first) {
  if (first == kNoState) return;
  ExitChildrenReverse(S(first).next_sibling);
  if (active_[Index(first)] != 0) ExitState(first);
}

template <class Bb>
bool Machine<Bb>::SetConfigurationForTest(std::initializer_list<StateId> leaves) {
  if (!valid_ || in_step_) return false;
  ready_ = 0;
  if (!PlaceConfiguration(leaves)) return false;
  for (int i = 0; i < chart_->state_count; ++i) {
    const StateId x = static_cast<StateId>(i);
    const State<Bb>& s = S(x);
    ready_ += active_[Index(x)] != 0 && s.transition_count != s.event_candidates && Completed(x);
  }
  return true;
}

template <class Bb>
std::size_t Machine<Bb>::HeapBytes() const {
  return this->ServiceHeapBytes() + this->ConfigurationHeapBytes();
}

}  // namespace kse::rt
