// Test support: the chart builder, the Gaia templates and trace helpers.
#include "test_chart.h"

#include <algorithm>

#include "model/statechart.h"
#include "transform/step_plan.h"

namespace kse::rt::testing {

ChartBuilder::ChartBuilder(std::string name) : name_(std::move(name)) {}

StateId ChartBuilder::Add(Kind kind, StateId parent, const std::string& name, Activity<TB> activity) {
  const auto id = static_cast<StateId>(states_.size());
  paths_.push_back(parent == kNoState ? name : paths_[static_cast<size_t>(parent)] + "/" + name);
  states_.push_back(State<TB>{kind, parent, kNoState, kNoState, 0, 0, kNoState, 0, activity, 0, -1, 0, false, nullptr});
  last_child_.push_back(kNoState);
  if (parent != kNoState) {
    StateId& last = last_child_[static_cast<size_t>(parent)];
    if (last == kNoState) {
      states_[static_cast<size_t>(parent)].first_child = id;
    } else {
      states_[static_cast<size_t>(last)].next_sibling = id;
    }
    last = id;
  }
  return id;
}

int ChartBuilder::Tr(StateId source, StateId target, Guard<TB> guard, Action<TB> action, EventId event) {
  const int order = static_cast<int>(transitions_.size());
  transitions_.push_back(Tr_{Transition<TB>{source, target, event, guard, action, kNoState, 0, 0, 0, kNoState, false, nullptr}, order});
  auto name = [&](StateId s) {
    const std::string& p = paths_[static_cast<size_t>(s)];
    return p.substr(p.rfind('/') + 1);
  };
  origins_.push_back(name(source) + "->" + name(target));
  return order;
}

void ChartBuilder::SetGuard(StateId source, StateId target, Guard<TB> guard) {
  for (Tr_& t : transitions_) {
    if (t.row.source == source && t.row.target == target) {
      t.row.guard = guard;
      return;
    }
  }
}

void ChartBuilder::SetAction(StateId source, StateId target, Action<TB> action) {
  for (Tr_& t : transitions_) {
    if (t.row.source == source && t.row.target == target) {
      t.row.action = action;
      return;
    }
  }
}

void ChartBuilder::On(StateId source, StateId target, EventId event) {
  for (Tr_& t : transitions_) {
    if (t.row.source == source && t.row.target == target) {
      t.row.event = event;
      return;
    }
  }
}

void ChartBuilder::SetKind(StateId state, Kind kind) { states_[static_cast<size_t>(state)].kind = kind; }

namespace {
Kind KindAt(const std::vector<Kind>& kinds, size_t i) { return i < kinds.size() ? kinds[i] : Kind::kBasic; }
}  // namespace

std::vector<StateId> ChartBuilder::Sequence(StateId f, const std::vector<std::string>& terms,
                                            const std::vector<Kind>& kinds) {
  std::vector<StateId> ids;
  StateId prev = Add(Kind::kStart, f, "start");
  for (size_t i = 0; i < terms.size(); ++i) {
    const StateId t = Add(KindAt(kinds, i), f, terms[i]);
    ids.push_back(t);
    Tr(prev, t);
    prev = t;
  }
  Tr(prev, Add(Kind::kEnd, f, "end"));
  return ids;
}

std::vector<StateId> ChartBuilder::Choice(StateId f, const std::vector<std::string>& terms,
                                          const std::vector<Kind>& kinds) {
  const StateId start = Add(Kind::kStart, f, "start");
  const StateId cond = Add(Kind::kCondition, f, "condition");
  std::vector<StateId> ids;
  for (size_t i = 0; i < terms.size(); ++i) ids.push_back(Add(KindAt(kinds, i), f, terms[i]));
  const StateId end = Add(Kind::kEnd, f, "end");
  Tr(start, cond);
  for (StateId t : ids) Tr(cond, t);
  for (auto it = ids.rbegin(); it != ids.rend(); ++it) Tr(*it, end);  // last term first, as the original
  return ids;
}

std::vector<StateId> ChartBuilder::Parallel(StateId f, const std::vector<std::string>& terms,
                                            const std::vector<Kind>& kinds) {
  const StateId start = Add(Kind::kStart, f, "start");
  const StateId conj = Add(Kind::kAnd, f, "parallel");
  const StateId end = Add(Kind::kEnd, f, "end");
  Tr(start, conj);
  Tr(conj, end);
  std::vector<StateId> ids;
  for (size_t i = 0; i < terms.size(); ++i) {
    const StateId region = Add(Kind::kOr, conj, "region" + std::to_string(i + 1));
    const StateId rs = Add(Kind::kStart, region, "start");
    const StateId t = Add(KindAt(kinds, i), region, terms[i]);
    const StateId re = Add(Kind::kEnd, region, "end");
    Tr(rs, t);
    Tr(t, re);
    ids.push_back(t);
  }
  return ids;
}

StateId ChartBuilder::Option(StateId f, const std::string& x, Kind kind) {
  const StateId s = Add(Kind::kStart, f, "start");
  const StateId c = Add(Kind::kCondition, f, "condition");
  const StateId t = Add(kind, f, x);
  const StateId e = Add(Kind::kEnd, f, "end");
  Tr(s, c);
  Tr(c, t);
  Tr(c, e);
  Tr(t, e);
  return t;
}

StateId ChartBuilder::Star(StateId f, const std::string& x, Kind kind) {
  const StateId s = Add(Kind::kStart, f, "start");
  const StateId c = Add(Kind::kCondition, f, "condition");
  const StateId t = Add(kind, f, x);
  const StateId e = Add(Kind::kEnd, f, "end");
  Tr(s, c);
  Tr(c, t);
  Tr(t, t);
  Tr(c, e);
  Tr(t, e);
  return t;
}

StateId ChartBuilder::Plus(StateId f, const std::string& x, Kind kind) {
  const StateId s = Add(Kind::kStart, f, "start");
  const StateId t = Add(kind, f, x);
  const StateId e = Add(Kind::kEnd, f, "end");
  Tr(s, t);
  Tr(t, t);
  Tr(t, e);
  return t;
}

StateId ChartBuilder::Forever(StateId f, const std::string& x, Kind kind) {
  const StateId s = Add(Kind::kStart, f, "start");
  const StateId t = Add(kind, f, x);
  Tr(s, t);
  Tr(t, t);
  return t;
}

std::vector<StateId> ChartBuilder::Replicate(StateId f, const std::string& x, int n) {
  SetKind(f, Kind::kAnd);
  std::vector<StateId> ids;
  for (int k = 1; k <= n; ++k) {
    const StateId region = Add(Kind::kOr, f, x + "#" + std::to_string(k));
    const StateId s = Add(Kind::kStart, region, "start");
    const StateId t = Add(Kind::kBasic, region, x);
    const StateId e = Add(Kind::kEnd, region, "end");
    Tr(s, t);
    Tr(t, t);  // the copy's `~`
    Tr(t, e);
    ids.push_back(t);
  }
  return ids;
}

namespace {

::kse::StateKind ModelKind(Kind kind) {
  switch (kind) {
    case Kind::kOr: return ::kse::StateKind::kOr;
    case Kind::kAnd: return ::kse::StateKind::kAnd;
    case Kind::kBasic: return ::kse::StateKind::kBasic;
    case Kind::kStart: return ::kse::StateKind::kStart;
    case Kind::kEnd: return ::kse::StateKind::kEnd;
    case Kind::kCondition: return ::kse::StateKind::kCondition;
  }
  return ::kse::StateKind::kOr;
}

}  // namespace

bool ChartBuilder::Plannable() const {
  // The rows a machine rejects before it reads the plan (a transition at the root or out of
  // range, a child chain that is not a tree) get no plan: the planner assumes a checked chart.
  const int n = static_cast<int>(states_.size());
  for (const Tr_& t : transitions_) {
    if (t.row.source <= 0 || t.row.source >= n || t.row.target <= 0 || t.row.target >= n) return false;
  }
  return n > 0 && states_[0].parent == kNoState;
}

void ChartBuilder::Plan(const std::vector<Tr_>& sorted) {
  // The rows as a model chart (kinds, tree, transitions in creation order with an event trigger
  // and a guard where the row has one), planned by the generator's own pass.
  ::kse::Statechart model;
  model.name = name_;
  for (size_t i = 0; i < states_.size(); ++i) {
    const std::string& p = paths_[i];
    model.AddState(ModelKind(states_[i].kind), p.substr(p.rfind('/') + 1), std::to_string(i), states_[i].parent, {});
  }
  for (const Tr_& t : transitions_) {
    ::kse::Transition mt;
    mt.source = t.row.source;
    mt.target = t.row.target;
    if (t.row.event != kNoEvent || t.row.guard != nullptr) {
      mt.expr.emplace();
      if (t.row.event != kNoEvent) mt.expr->event = ::kse::EventTrigger{"event" + std::to_string(t.row.event), {}, false, {}};
      if (t.row.guard != nullptr) mt.expr->guard = ::kse::Expr{};
    }
    model.transitions.push_back(std::move(mt));
  }
  const ::kse::StepPlan plan = ::kse::PlanSteps(model);
  lists_.clear();
  candidates_.assign(sorted.size(), 0);
  // Row r of the table is transition sorted[r].order of the model (both grouped by source, stable).
  for (size_t r = 0; r < sorted.size(); ++r) {
    const ::kse::SegmentPlan& seg = plan.segments[static_cast<size_t>(sorted[r].order)];
    Transition<TB>& row = rows_[r];
    row.exit = static_cast<StateId>(seg.exit);
    row.list_first = static_cast<std::int32_t>(lists_.size());
    row.path_count = static_cast<std::int16_t>(seg.path.size());
    row.entry_count = static_cast<std::int16_t>(seg.entry.size());
    row.activity_region = static_cast<StateId>(seg.activity_region);
    row.into_condition = seg.branches_of != ::kse::kNoState;
    for (int x : seg.path) lists_.push_back(static_cast<StateId>(x));
    for (int x : seg.entry) lists_.push_back(static_cast<StateId>(x));
  }
  for (size_t i = 0; i < states_.size(); ++i) {
    const ::kse::StatePlan& sp = plan.states[i];
    State<TB>& s = states_[i];
    s.start = static_cast<StateId>(sp.start);
    s.event_candidates = static_cast<std::int16_t>(sp.event_candidates.size());
    s.completion_count = static_cast<std::int16_t>(sp.can_complete ? static_cast<int>(sp.completion.size()) : -1);
    s.completion_first = static_cast<std::int32_t>(lists_.size());
    for (int x : sp.completion) lists_.push_back(static_cast<StateId>(x));
    s.ready_weight = static_cast<std::int8_t>(sp.ready_weight);
    s.ready_and = sp.ready_and;
    int k = s.first_transition;
    for (const std::vector<int>* group : {&sp.event_candidates, &sp.eventless_candidates, &sp.branches}) {
      for (int index : *group) candidates_[static_cast<size_t>(k++)] = static_cast<TransitionId>(plan.segments[static_cast<size_t>(index)].row);
    }
  }
}

const Chart<TB>& ChartBuilder::Build() {
  for (size_t i = 0; i < states_.size(); ++i) {
    states_[i].path = paths_[i].c_str();
    states_[i].first_transition = 0;
    states_[i].transition_count = 0;
  }
  std::vector<Tr_> sorted = transitions_;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Tr_& a, const Tr_& b) { return a.row.source < b.row.source; });
  rows_.clear();
  for (size_t i = 0; i < sorted.size(); ++i) {
    Transition<TB> row = sorted[i].row;
    row.origin = origins_[static_cast<size_t>(sorted[i].order)].c_str();
    State<TB>& s = states_[static_cast<size_t>(row.source)];
    if (s.transition_count == 0) s.first_transition = static_cast<TransitionId>(i);
    ++s.transition_count;
    rows_.push_back(row);
  }
  lists_.clear();
  candidates_.clear();
  if (Plannable()) Plan(sorted);
  event_ptrs_.clear();
  for (const std::string& e : event_names_) event_ptrs_.push_back(e.c_str());
  timer_ptrs_.clear();
  for (const std::string& t : timer_names_) timer_ptrs_.push_back(t.c_str());
  chart_ = Chart<TB>{name_.c_str(),
                     states_.data(),
                     static_cast<int>(states_.size()),
                     rows_.data(),
                     static_cast<int>(rows_.size()),
                     event_ptrs_.data(),
                     static_cast<int>(event_ptrs_.size()),
                     timer_ptrs_.data(),
                     static_cast<int>(timer_ptrs_.size()),
                     candidates_.empty() ? nullptr : candidates_.data(),
                     lists_.data(),
                     static_cast<int>(lists_.size())};
  return chart_;
}

StateId ChartBuilder::Find(const std::string& path) const {
  for (size_t i = 0; i < paths_.size(); ++i) {
    if (paths_[i] == path) return static_cast<StateId>(i);
  }
  return kNoState;
}

StateId ChartBuilder::Child(StateId parent, const std::string& name) const {
  return Find(paths_[static_cast<size_t>(parent)] + "/" + name);
}

std::string Config(const Engine& engine, const std::string& strip_prefix) {
  std::string text;
  for (std::string path : engine.ActiveConfiguration()) {
    if (!strip_prefix.empty() && path.compare(0, strip_prefix.size(), strip_prefix) == 0) {
      path = path.substr(strip_prefix.size());
    }
    if (!text.empty()) text += ", ";
    text += path;
  }
  return text;
}

std::string Order(const TB& bb) {
  std::string text;
  for (int n : bb.order) {
    if (!text.empty()) text += " ";
    text += std::to_string(n);
  }
  return text;
}

}  // namespace kse::rt::testing
