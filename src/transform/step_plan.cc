// PlanSteps: rules 6-13 of docs/semantics.md decided per chart, once.
#include "transform/step_plan.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace kse {

bool HasEvent(const Transition& transition) { return transition.expr && transition.expr->event; }

bool IsGuarded(const Transition& transition) {
  if (!transition.expr) return false;
  if (transition.expr->guard) return true;
  const auto& event = transition.expr->event;
  if (!event || !event->is_message) return false;
  return std::any_of(event->arguments.begin(), event->arguments.end(), [](const std::string& a) { return a != "_"; });
}

namespace {

class Planner {
 public:
  explicit Planner(const Statechart& chart) : chart_(chart) {}

  StepPlan Run() {
    const size_t states = chart_.states.size();
    plan_.states.assign(states, StatePlan{});
    plan_.segments.assign(chart_.transitions.size(), SegmentPlan{});
    Rows();
    for (size_t i = 0; i < chart_.transitions.size(); ++i) Segment(static_cast<int>(i));
    for (StateId s = 0; s < static_cast<StateId>(states); ++s) Candidates(s);
    for (StateId s = 0; s < static_cast<StateId>(states); ++s) Completion(s);
    for (StateId s = 0; s < static_cast<StateId>(states); ++s) Ready(s);
    for (StateId s : PostOrder()) PassFacts(s);
    SegmentPlan start;
    EnterDefault(start, 0);
    plan_.start_entry = std::move(start.entry);
    return std::move(plan_);
  }

 private:
  StateKind Kind(StateId s) const { return chart_.state(s).kind; }
  StateId Parent(StateId s) const { return chart_.state(s).parent; }
  const std::vector<StateId>& Children(StateId s) const { return chart_.state(s).children; }
  StatePlan& At(StateId s) { return plan_.states[static_cast<size_t>(s)]; }

  /// The table order: transitions grouped by source (ascending state id), model order inside.
  void Rows() {
    std::vector<int>& rows = plan_.rows;
    rows.resize(chart_.transitions.size());
    for (size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<int>(i);
    std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) {
      return chart_.transitions[static_cast<size_t>(a)].source < chart_.transitions[static_cast<size_t>(b)].source;
    });
    for (size_t r = 0; r < rows.size(); ++r) plan_.segments[static_cast<size_t>(rows[r])].row = static_cast<int>(r);
    // first_row_[s] .. first_row_[s + 1]: the rows whose source is s.
    first_row_.assign(chart_.states.size() + 1, 0);
    for (const Transition& t : chart_.transitions) ++first_row_[static_cast<size_t>(t.source) + 1];
    for (size_t s = 1; s < first_row_.size(); ++s) first_row_[s] += first_row_[s - 1];
  }

  /// Rule 10: the least common proper ancestor, lifted above an AND (a transition between its
  /// regions leaves and re-enters the whole AND).
  StateId Lca(StateId a, StateId b) const {
    std::vector<StateId> up;
    for (StateId x = Parent(a); x != kNoState; x = Parent(x)) up.push_back(x);
    StateId lca = 0;
    for (StateId y = Parent(b); y != kNoState; y = Parent(y)) {
      if (std::find(up.begin(), up.end(), y) != up.end()) {
        lca = y;
        break;
      }
    }
    while (Kind(lca) == StateKind::kAnd) lca = Parent(lca);
    return lca;
  }

  void Segment(int index) {
    const Transition& t = chart_.transitions[static_cast<size_t>(index)];
    SegmentPlan& seg = plan_.segments[static_cast<size_t>(index)];
    seg.has_event = HasEvent(t);
    seg.guarded = IsGuarded(t);
    seg.lca = Lca(t.source, t.target);
    StateId top = t.source;
    while (Parent(top) != seg.lca) top = Parent(top);
    seg.exit = Kind(top) == StateKind::kCondition ? kNoState : top;
    const bool into_condition = Kind(t.target) == StateKind::kCondition;
    const StateId first = into_condition ? Parent(t.target) : t.target;
    for (StateId x = first; x != seg.lca; x = Parent(x)) seg.path.push_back(x);
    std::reverse(seg.path.begin(), seg.path.end());
    for (StateId x : seg.path) At(x).stamp_entered = true;
    if (!seg.path.empty()) EnterPath(seg, 0, !into_condition);
    if (Kind(t.target) == StateKind::kBasic) {
      seg.activity_region = Parent(t.target);
      At(seg.activity_region).stamp_activity = true;
    }
    if (into_condition) {
      seg.branches_of = t.target;
      plan_.any_condition = true;
    }
    seg.unconditional = !seg.has_event && !seg.guarded && !into_condition;
  }

  /// Entry along the path from path[j] down (rule 10): outer to inner, an AND's other regions by
  /// default in model order, the target by default at the end unless it is a CONDITION's parent.
  void EnterPath(SegmentPlan& seg, size_t j, bool default_at_end) {
    const StateId x = seg.path[j];
    seg.entry.push_back(x);
    if (j + 1 == seg.path.size()) {
      if (default_at_end) EnterInside(seg, x);
      return;
    }
    if (Kind(x) != StateKind::kAnd) return EnterPath(seg, j + 1, default_at_end);
    for (StateId r : Children(x)) {
      if (r == seg.path[j + 1]) {
        EnterPath(seg, j + 1, default_at_end);
      } else {
        EnterDefault(seg, r);
      }
    }
  }
  void EnterDefault(SegmentPlan& seg, StateId s) {
    seg.entry.push_back(s);
    EnterInside(seg, s);
  }
  void EnterInside(SegmentPlan& seg, StateId s) {
    if (Kind(s) == StateKind::kOr) {
      for (StateId c : Children(s)) {
        if (Kind(c) == StateKind::kStart) EnterDefault(seg, c);
      }
    } else if (Kind(s) == StateKind::kAnd) {
      for (StateId r : Children(s)) EnterDefault(seg, r);
    }
  }

  /// Rule 8: a state's transitions, guarded before unguarded, model order inside.
  void Candidates(StateId s) {
    StatePlan& sp = At(s);
    for (StateId c : Children(s)) {
      if (Kind(c) == StateKind::kStart) sp.start = c;
      if (Kind(c) == StateKind::kEnd) sp.end = c;
    }
    const auto first = plan_.rows.begin() + first_row_[static_cast<size_t>(s)];
    const auto last = plan_.rows.begin() + first_row_[static_cast<size_t>(s) + 1];
    for (int guarded = 1; guarded >= 0; --guarded) {
      for (auto it = first; it != last; ++it) {
        const SegmentPlan& seg = plan_.segments[static_cast<size_t>(*it)];
        if (seg.guarded != (guarded == 1)) continue;
        if (Kind(s) == StateKind::kCondition) {
          sp.branches.push_back(*it);
        } else {
          (seg.has_event ? sp.event_candidates : sp.eventless_candidates).push_back(*it);
        }
      }
    }
  }
  /// Rule 7.
  void Completion(StateId s) {
    StatePlan& sp = At(s);
    switch (Kind(s)) {
      case StateKind::kBasic:
      case StateKind::kStart: sp.can_complete = true; break;
      case StateKind::kOr:
        sp.can_complete = sp.end != kNoState;
        if (sp.can_complete) sp.completion.push_back(s);
        break;
      case StateKind::kAnd:
        sp.can_complete = true;
        for (StateId r : Children(s)) {
          if (At(r).end == kNoState) sp.can_complete = false;
          sp.completion.push_back(r);
        }
        if (!sp.can_complete) sp.completion.clear();
        break;
      case StateKind::kEnd:
      case StateKind::kCondition: break;
    }
  }

  void Ready(StateId s) {
    StatePlan& sp = At(s);
    const StateKind kind = Kind(s);
    if (kind == StateKind::kBasic || kind == StateKind::kStart) sp.ready_weight = !sp.eventless_candidates.empty();
    if (kind != StateKind::kEnd) return;
    const StateId p = Parent(s);
    sp.ready_weight = !At(p).eventless_candidates.empty();
    const StateId g = Parent(p);
    sp.ready_and = g != kNoState && Kind(g) == StateKind::kAnd && !At(g).eventless_candidates.empty();
  }

  /// Every state, children before their parent (iterative: a deep chart needs no deep stack).
  std::vector<StateId> PostOrder() const {
    std::vector<StateId> order, todo{0};
    while (!todo.empty()) {
      const StateId s = todo.back();
      todo.pop_back();
      order.push_back(s);
      for (StateId c : Children(s)) todo.push_back(c);
    }
    std::reverse(order.begin(), order.end());
    return order;
  }

  /// Rule 6's pass, for a state whose children are done.
  void PassFacts(StateId s) {
    StatePlan& sp = At(s);
    if (Kind(s) == StateKind::kCondition) return;  // never active: its rows are branches
    bool inside = false;
    if (Kind(s) == StateKind::kOr) {
      for (StateId c : Children(s)) sp.pass_may_fire |= At(c).visited_by_pass;
      inside = sp.pass_may_fire;
    } else if (Kind(s) == StateKind::kAnd) {
      for (StateId r : Children(s)) inside |= At(r).pass_may_fire;
    }
    sp.visited_by_pass =
        !sp.event_candidates.empty() || (!sp.eventless_candidates.empty() && sp.can_complete) || inside;
  }

  const Statechart& chart_;
  StepPlan plan_;
  std::vector<std::ptrdiff_t> first_row_;
};

}  // namespace

StepPlan PlanSteps(const Statechart& chart) { return Planner(chart).Run(); }

}  // namespace kse
