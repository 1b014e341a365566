// The template definitions of Machine<Bb>: checking the tables, the step, entry and exit.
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
  valid_ = Validate();
  if (!valid_) return;
  this->SizeConfiguration(chart.state_count);
  BuildIndex();
}

template <class Bb>
void Machine<Bb>::BuildIndex() {
  const Chart<Bb>& c = *chart_;
  info_.assign(Index(static_cast<StateId>(c.state_count)), StateInfo{});
  cand_.reserve(static_cast<std::size_t>(c.transition_count));
  // Appends the rows of `s` that `want` accepts, guarded ones first, model order inside (rule 8).
  const auto add = [&](const State<Bb>& s, auto want) {
    for (int guarded = 1; guarded >= 0; --guarded) {
      for (int i = 0; i < s.transition_count; ++i) {
        const TransitionId id = static_cast<TransitionId>(s.first_transition + i);
        const Transition<Bb>& t = T(id);
        if ((t.guard != nullptr) != (guarded == 1) || !want(t)) continue;
        Candidate cd{t.guard, t.action, id, t.event, t.target, kNoState, t.source, t.target,
                     S(t.target).parent, S(t.target).kind};
        cd.lca = Lca(t.source, t.target);
        while (S(cd.top).parent != cd.lca) cd.top = S(cd.top).parent;
        if (cd.target_kind == Kind::kCondition) cd.first = cd.target_parent;
        cand_.push_back(cd);
      }
    }
  };
  const auto here = [this] { return static_cast<std::int16_t>(cand_.size()); };
  for (int i = 0; i < c.state_count; ++i) {
    const State<Bb>& s = c.states[i];
    StateInfo& in = info_[Index(static_cast<StateId>(i))];
    for (StateId ch = s.first_child; s.kind == Kind::kOr && ch != kNoState; ch = S(ch).next_sibling) {
      if (S(ch).kind == Kind::kStart) in.start = ch;
    }
    if (s.kind == Kind::kCondition) {
      in.branch_first = here();
      add(s, [](const Transition<Bb>&) { return true; });
      in.branch_count = static_cast<std::int16_t>(here() - in.branch_first);
      continue;
    }
    in.event_first = here();
    add(s, [](const Transition<Bb>& t) { return t.event != kNoEvent; });
    in.event_count = static_cast<std::int16_t>(here() - in.event_first);
    in.eventless_first = here();
    add(s, [](const Transition<Bb>& t) { return t.event == kNoEvent; });
    in.eventless_count = static_cast<std::int16_t>(here() - in.eventless_first);
  }
  for (int i = 0; i < c.state_count; ++i) {
    const State<Bb>& s = c.states[i];
    StateInfo& in = info_[Index(static_cast<StateId>(i))];
    if (s.kind == Kind::kBasic || s.kind == Kind::kStart) in.ready_weight = in.eventless_count != 0;
    if (s.kind != Kind::kEnd) continue;
    in.ready_weight = info_[Index(s.parent)].eventless_count != 0;
    const StateId g = S(s.parent).parent;
    in.ready_and = g != kNoState && S(g).kind == Kind::kAnd && info_[Index(g)].eventless_count != 0;
  }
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
void Machine<Bb>::Start() {
  if (!MayStart()) return;
  if (active_[0] != 0) ExitState(0);  // a finished run still shows root/END
  Started();
  EnterDefault(0);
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
    const StateInfo& in = info_[Index(c)];
    if (in.event_count != 0 && EventAvailable()) {
      const Try t = TryRange(in.event_first, in.event_count, Phase::kEvent, 0);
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
    const State<Bb>& cs = S(c);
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
    const StateInfo& in = info_[Index(c)];
    if (in.eventless_count != 0 && Completed(c) &&
        TryRange(in.eventless_first, in.eventless_count, Phase::kEventless, 0) == Try::kFire) {
      FireChain();
      return true;
    }
  }
  return false;
}

template <class Bb>
typename Machine<Bb>::Try Machine<Bb>::TryRange(int first, int count, Phase phase, int depth) {
  for (int k = first; k < first + count; ++k) {
    const EventId e = cand_[Index(static_cast<StateId>(k))].event;
    // The event phase holds only event rows, the eventless phase only eventless ones; a branch
    // with an event needs the step's event.
    if (phase == Phase::kEvent) {
      if (e != current_.id) continue;
    } else if (phase == Phase::kBranch && e != kNoEvent && (!EventAvailable() || e != current_.id)) {
      continue;
    }
    const Try r = TryOne(k, depth);
    if (r != Try::kNo) return r;
  }
  return Try::kNo;
}

template <class Bb>
typename Machine<Bb>::Try Machine<Bb>::TryOne(int candidate, int depth) {
  const Candidate& cd = cand_[Index(static_cast<StateId>(candidate))];
  if (cd.guard != nullptr && !cd.guard(*bb_, *this)) return Try::kNo;
  chain_[Index(static_cast<StateId>(depth))] = static_cast<std::int16_t>(candidate);
  if (cd.target_kind == Kind::kCondition) {
    if (depth + 1 >= kMaxDepth) return Try::kNo;  // a chain of conditions longer than any template makes
    const StateInfo& ti = info_[Index(cd.target)];
    return TryRange(ti.branch_first, ti.branch_count, Phase::kBranch, depth + 1);
  }
  chain_len_ = depth + 1;
  if (cd.target_kind == Kind::kBasic && ran_activity_[Index(cd.target_parent)] == stamp_) return Try::kDeferred;
  return EntersStateTwice() ? Try::kDeferred : Try::kFire;
}

template <class Bb>
bool Machine<Bb>::EntersStateTwice() const {
  for (int k = 0; k < chain_len_; ++k) {
    const Candidate& cd = cand_[Index(chain_[Index(static_cast<StateId>(k))])];
    for (StateId x = cd.first; x != cd.lca; x = S(x).parent) {
      if (entered_[Index(x)] == stamp_) return true;
    }
  }
  return false;
}

template <class Bb>
bool Machine<Bb>::Completed(StateId state) const {
  const State<Bb>& s = S(state);
  switch (s.kind) {
    case Kind::kBasic:
    case Kind::kStart:
      return true;
    case Kind::kOr: {
      const StateId c = active_child_[Index(state)];
      return c != kNoState && S(c).kind == Kind::kEnd;
    }
    case Kind::kAnd:
      for (StateId r = s.first_child; r != kNoState; r = S(r).next_sibling) {
        if (!Completed(r)) return false;
      }
      return true;
    case Kind::kEnd:
    case Kind::kCondition:
      break;
  }
  return false;
}

template <class Bb>
void Machine<Bb>::FireChain() {
  // MayFire without its argument on the hot path: the row is looked up only for the error.
  if (fired_ >= max_microsteps_) return ReportLivelock(cand_[Index(chain_[0])].id);
  ++fired_;
  // chain_ stays as it is while the segments fire: only a pass's candidate search writes it, and
  // actions and activities cannot start one (Step from user code is E201).
  const int len = chain_len_;
  for (int k = 0; k < len; ++k) {
    const Candidate& cd = cand_[Index(chain_[Index(static_cast<StateId>(k))])];
    if (observer_ != nullptr) observer_->OnTransition(*this, cd.id);
    if (active_[Index(cd.top)] != 0) ExitState(cd.top);
    if (cd.action != nullptr) cd.action(*bb_, *this);
    const bool default_at_end = cd.target_kind != Kind::kCondition;
    if (cd.first != cd.lca && S(cd.first).parent == cd.lca) {  // the common case: a path of one state
      if (active_[Index(cd.first)] == 0) EnterState(cd.first);
      if (default_at_end) EnterInside(cd.first);
    } else {
      std::array<StateId, kMaxDepth> path;
      int n = 0;
      for (StateId x = cd.first; x != cd.lca; x = S(x).parent) path[Index(static_cast<StateId>(n++))] = x;
      if (n > 0) EnterPath(path.data(), n - 1, default_at_end);
    }
    if (!running_) return;  // the root reached its END
  }
}

template <class Bb>
StateId Machine<Bb>::Lca(StateId a, StateId b) const {
  std::array<StateId, kMaxDepth> up;
  int n = 0;
  for (StateId x = S(a).parent; x != kNoState; x = S(x).parent) up[Index(static_cast<StateId>(n++))] = x;
  StateId lca = 0;
  for (StateId y = S(b).parent; y != kNoState && lca == 0; y = S(y).parent) {
    for (int i = 0; i < n; ++i) {
      if (up[Index(static_cast<StateId>(i))] == y) {
        lca = y;
        break;
      }
    }
  }
  // A transition between regions of an AND leaves and re-enters the whole AND.
  while (S(lca).kind == Kind::kAnd) lca = S(lca).parent;
  return lca;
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
  const StateInfo& in = info_[Index(state)];
  ready_ = static_cast<std::int16_t>(ready_ + in.ready_weight);
  if (in.ready_and && Completed(S(s.parent).parent)) ++ready_;
  if (observer_ != nullptr) observer_->OnEntered(*this, state);
  if (s.kind == Kind::kBasic) {
    ran_activity_[Index(s.parent)] = stamp_;
    if (s.activity != nullptr) s.activity(*bb_, *this);
  } else if (s.kind == Kind::kEnd && s.parent == 0) {
    Finish();
  }
}

template <class Bb>
void Machine<Bb>::EnterInside(StateId state) {
  const State<Bb>& s = S(state);
  if (s.kind == Kind::kOr) {
    EnterDefault(info_[Index(state)].start);
  } else if (s.kind == Kind::kAnd) {
    for (StateId r = s.first_child; r != kNoState; r = S(r).next_sibling) EnterDefault(r);
  }
}

template <class Bb>
void Machine<Bb>::EnterPath(const StateId* path, int j, bool default_at_end) {
  const StateId x = path[j];
  if (active_[Index(x)] == 0) EnterState(x);
  if (j == 0) {
    if (default_at_end) EnterInside(x);
    return;
  }
  if (S(x).kind == Kind::kAnd) {
    for (StateId r = S(x).first_child; r != kNoState; r = S(r).next_sibling) {
      if (r == path[j - 1]) {
        EnterPath(path, j - 1, default_at_end);
      } else if (active_[Index(r)] == 0) {
        EnterDefault(r);
      }
    }
  } else {
    EnterPath(path, j - 1, default_at_end);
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
  const StateInfo& in = info_[Index(state)];
  ready_ = static_cast<std::int16_t>(ready_ - in.ready_weight);
  if (in.ready_and && Completed(S(s.parent).parent)) --ready_;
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
    ready_ += active_[Index(x)] != 0 && info_[Index(x)].eventless_count != 0 && Completed(x);
  }
  return true;
}

template <class Bb>
std::size_t Machine<Bb>::HeapBytes() const {
  return this->ServiceHeapBytes() + this->ConfigurationHeapBytes() + cand_.capacity() * sizeof(Candidate) +
         info_.capacity() * sizeof(StateInfo);
}

}  // namespace kse::rt
