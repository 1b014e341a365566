// DiffModels: match the two state trees, then compare everything hanging off matched states.
#include "model/model_diff.h"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

namespace kse {
namespace {

using Subject = ModelChange::Subject;
using Kind = ModelChange::Kind;

bool IsComposite(const State& s) { return s.kind == StateKind::kOr || s.kind == StateKind::kAnd; }

/// The kinds of a subtree, nested: two states with one shape differ at most in names.
std::string Shape(const Statechart& chart, StateId id) {
  const State& s = chart.state(id);
  std::string shape = StateKindName(s.kind);
  if (s.children.empty()) return shape;
  shape += "(";
  for (StateId c : s.children) shape += Shape(chart, c) + ",";
  return shape + ")";
}

/// A transition as a reader names it: `SCOPE: src -> tgt` for siblings, full paths otherwise.
std::string TransitionName(const Statechart& chart, const Transition& t) {
  const State& source = chart.state(t.source);
  const State& target = chart.state(t.target);
  std::string name = source.parent != kNoState && source.parent == target.parent
                         ? chart.Path(source.parent) + ": " + source.name + " -> " + target.name
                         : chart.Path(t.source) + " -> " + chart.Path(t.target);
  if (t.index > 0) name += " #" + std::to_string(t.index + 1);
  return name;
}

std::string Binding(const ActivityBinding& a) {
  switch (a.kind) {
    case ActivityBinding::Kind::kProfile: return "profile activity " + a.target;
    case ActivityBinding::Kind::kUser: return "user function " + a.target + (a.header.empty() ? "" : " (" + a.header + ")");
    case ActivityBinding::Kind::kSkeleton: return "skeleton";
  }
  return "skeleton";
}

std::string Fields(const EventDecl& e) {
  std::string text;
  for (const auto& [name, type] : e.fields) text += (text.empty() ? "" : ", ") + name + ": " + type;
  return text.empty() ? "no fields" : text;
}

std::string VariableText(const Variable& v) { return v.type + (v.init ? " = " + *v.init : ""); }

class Differ {
 public:
  Differ(const Statechart& a, const Statechart& b)
      : old_(a), new_(b), to_new_(a.states.size(), kNoState), to_old_(b.states.size(), kNoState) {}

  ModelDiff Run() {
    if (old_.framework != new_.framework) {
      Add(Subject::kFramework, Kind::kChanged, "", "", Or(old_.framework), Or(new_.framework), {});
    }
    if (!old_.states.empty() && !new_.states.empty()) {
      Pair(0, 0);
      MatchChildren(0, 0);
    }
    States();
    Transitions();
    Variables();
    Events();
    Activities();
    Types();
    Roles();
    return std::move(diff_);
  }

 private:
  static std::string Or(const std::string& s) { return s.empty() ? "(none)" : s; }

  void Add(Subject subject, Kind kind, std::string what, std::string aspect, std::string before, std::string after,
           SourceRange origin, bool behavioral = true) {
    diff_.changes.push_back(ModelChange{subject, kind, std::move(what), std::move(aspect), std::move(before),
                                        std::move(after), std::move(origin), behavioral});
  }

  void Pair(StateId a, StateId b) {
    to_new_[static_cast<size_t>(a)] = b;
    to_old_[static_cast<size_t>(b)] = a;
  }

  void MatchChildren(StateId a, StateId b) {
    const std::vector<StateId>& olds = old_.state(a).children;
    const std::vector<StateId>& news = new_.state(b).children;
    for (StateId o : olds) {
      for (StateId n : news) {
        if (to_old_[static_cast<size_t>(n)] == kNoState && old_.state(o).name == new_.state(n).name) {
          Pair(o, n);
          break;
        }
      }
    }
    // What is left pairs up as a rename when only the names differ.
    for (StateId o : olds) {
      if (to_new_[static_cast<size_t>(o)] != kNoState) continue;
      for (StateId n : news) {
        if (to_old_[static_cast<size_t>(n)] != kNoState) continue;
        const State& so = old_.state(o);
        const State& sn = new_.state(n);
        if (so.kind == sn.kind && so.label == sn.label && Shape(old_, o) == Shape(new_, n)) {
          Pair(o, n);
          break;
        }
      }
    }
    for (StateId o : olds) {
      const StateId n = to_new_[static_cast<size_t>(o)];
      if (n != kNoState) MatchChildren(o, n);
    }
  }

  /// Number of states below `id`.
  static int Descendants(const Statechart& chart, StateId id) {
    int count = 0;
    for (StateId c : chart.state(id).children) count += 1 + Descendants(chart, c);
    return count;
  }

  static std::string KindText(const Statechart& chart, StateId id) {
    const int inside = Descendants(chart, id);
    std::string text = StateKindName(chart.state(id).kind);
    if (inside > 0) text += ", " + std::to_string(inside) + (inside == 1 ? " state inside" : " states inside");
    return text;
  }

  bool OldUnmatched(StateId id) const { return to_new_[static_cast<size_t>(id)] == kNoState; }
  bool NewUnmatched(StateId id) const { return to_old_[static_cast<size_t>(id)] == kNoState; }
  /// True when `id`'s parent is a state added (or removed) as a whole: its edges are part of that change.
  bool InNewOnly(StateId id) const { return new_.state(id).parent != kNoState && NewUnmatched(new_.state(id).parent); }
  bool InOldOnly(StateId id) const { return old_.state(id).parent != kNoState && OldUnmatched(old_.state(id).parent); }

  void States() {
    // Removed: only the topmost state of a removed subtree; the count says what went with it.
    for (size_t i = 0; i < old_.states.size(); ++i) {
      const State& s = old_.states[i];
      const StateId id = static_cast<StateId>(i);
      if (!OldUnmatched(id) || (s.parent != kNoState && OldUnmatched(s.parent))) continue;
      Add(Subject::kState, Kind::kRemoved, old_.Path(id), "", KindText(old_, id), "", s.origin);
    }
    for (size_t i = 0; i < new_.states.size(); ++i) {
      const State& s = new_.states[i];
      const StateId id = static_cast<StateId>(i);
      if (NewUnmatched(id)) {
        if (s.parent == kNoState || !NewUnmatched(s.parent)) {
          Add(Subject::kState, Kind::kAdded, new_.Path(id), "", "", KindText(new_, id), s.origin);
        }
        continue;
      }
      const State& o = old_.state(to_old_[i]);
      if (o.name != s.name) {
        // A composite's name is only a label; a basic state's name is the activity it runs.
        Add(Subject::kState, Kind::kChanged, new_.Path(id), "name", o.name, s.name, s.origin, !IsComposite(s));
      }
      if (o.kind != s.kind) {
        Add(Subject::kState, Kind::kChanged, new_.Path(id), "kind", StateKindName(o.kind), StateKindName(s.kind),
            s.origin);
      }
    }
  }

  using Key = std::tuple<StateId, StateId, int>;

  void Transitions() {
    std::map<Key, size_t> olds;  // keyed in the new model's state ids
    for (size_t i = 0; i < old_.transitions.size(); ++i) {
      const Transition& t = old_.transitions[i];
      const StateId s = to_new_[static_cast<size_t>(t.source)];
      const StateId g = to_new_[static_cast<size_t>(t.target)];
      if (s != kNoState && g != kNoState) olds[{s, g, t.index}] = i;
    }
    std::vector<bool> old_matched(old_.transitions.size(), false);
    for (const Transition& t : new_.transitions) {
      const auto it = olds.find({t.source, t.target, t.index});
      const SourceRange where = t.expr_origin.known() ? t.expr_origin : t.origin;
      if (it == olds.end()) {
        // Edges inside an added composite come with it.
        if (InNewOnly(t.source) && InNewOnly(t.target)) continue;
        Add(Subject::kTransition, Kind::kAdded, TransitionName(new_, t), "", "", t.expr_text, where);
        continue;
      }
      old_matched[it->second] = true;
      const Transition& o = old_.transitions[it->second];
      if (o.expr_text != t.expr_text) {
        Add(Subject::kTransition, Kind::kChanged, TransitionName(new_, t), "expression", o.expr_text, t.expr_text,
            where);
      }
    }
    for (size_t i = 0; i < old_.transitions.size(); ++i) {
      const Transition& t = old_.transitions[i];
      if (old_matched[i]) continue;
      if (InOldOnly(t.source) && InOldOnly(t.target)) continue;
      Add(Subject::kTransition, Kind::kRemoved, TransitionName(old_, t), "", t.expr_text, "",
          t.expr_origin.known() ? t.expr_origin : t.origin);
    }
    Priorities(olds);
  }

  /// The order in which a state's outgoing transitions are tried is its priority: compare it.
  void Priorities(const std::map<Key, size_t>& olds) {
    for (size_t i = 0; i < new_.states.size(); ++i) {
      const StateId source = static_cast<StateId>(i);
      if (NewUnmatched(source)) continue;
      std::vector<std::pair<size_t, std::string>> order;  // old position, target name, in new order
      std::string after;
      for (const Transition& t : new_.transitions) {
        if (t.source != source) continue;
        const auto it = olds.find({t.source, t.target, t.index});
        if (it == olds.end()) continue;
        order.emplace_back(it->second, new_.state(t.target).name);
      }
      bool same = true;
      for (size_t k = 1; k < order.size(); ++k) same = same && order[k - 1].first < order[k].first;
      if (same) continue;
      std::vector<std::pair<size_t, std::string>> before_order = order;
      std::sort(before_order.begin(), before_order.end());
      std::string before;
      for (const auto& [position, name] : before_order) before += (before.empty() ? "" : ", ") + name;
      for (const auto& [position, name] : order) after += (after.empty() ? "" : ", ") + name;
      Add(Subject::kPriority, Kind::kChanged, new_.Path(source), "order", before, after, new_.state(source).origin);
    }
  }

  void Variables() {
    for (const Variable& v : old_.variables) {
      if (FindVariable(new_, v.name) == nullptr) {
        Add(Subject::kVariable, Kind::kRemoved, v.name, "", VariableText(v), "", v.origin);
      }
    }
    for (const Variable& v : new_.variables) {
      const Variable* o = FindVariable(old_, v.name);
      if (o == nullptr) {
        Add(Subject::kVariable, Kind::kAdded, v.name, "", "", VariableText(v), v.origin);
        continue;
      }
      if (o->type != v.type) Add(Subject::kVariable, Kind::kChanged, v.name, "type", o->type, v.type, v.origin);
      if (o->init != v.init) {
        Add(Subject::kVariable, Kind::kChanged, v.name, "init", o->init.value_or("(none)"), v.init.value_or("(none)"),
            v.origin);
      }
      if (o->doc != v.doc) Add(Subject::kVariable, Kind::kChanged, v.name, "doc", o->doc, v.doc, v.origin, false);
    }
  }

  static const Variable* FindVariable(const Statechart& chart, const std::string& name) {
    for (const Variable& v : chart.variables) {
      if (v.name == name) return &v;
    }
    return nullptr;
  }

  void Events() {
    for (const EventDecl& e : old_.events) {
      if (FindEvent(new_, e.name) == nullptr) Add(Subject::kEvent, Kind::kRemoved, e.name, "", Fields(e), "", e.origin);
    }
    for (const EventDecl& e : new_.events) {
      const EventDecl* o = FindEvent(old_, e.name);
      if (o == nullptr) {
        Add(Subject::kEvent, Kind::kAdded, e.name, "", "", Fields(e), e.origin);
      } else if (o->fields != e.fields) {
        Add(Subject::kEvent, Kind::kChanged, e.name, "fields", Fields(*o), Fields(e), e.origin);
      }
    }
  }

  static const EventDecl* FindEvent(const Statechart& chart, const std::string& name) {
    for (const EventDecl& e : chart.events) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  void Activities() {
    for (const ActivityBinding& a : old_.activities) {
      if (FindActivity(new_, a.state) == nullptr) {
        Add(Subject::kActivity, Kind::kRemoved, a.state, "", Binding(a), "", a.origin);
      }
    }
    for (const ActivityBinding& a : new_.activities) {
      const ActivityBinding* o = FindActivity(old_, a.state);
      if (o == nullptr) {
        Add(Subject::kActivity, Kind::kAdded, a.state, "", "", Binding(a), a.origin);
      } else if (Binding(*o) != Binding(a)) {
        Add(Subject::kActivity, Kind::kChanged, a.state, "binding", Binding(*o), Binding(a), a.origin);
      }
    }
  }

  static const ActivityBinding* FindActivity(const Statechart& chart, const std::string& state) {
    for (const ActivityBinding& a : chart.activities) {
      if (a.state == state) return &a;
    }
    return nullptr;
  }

  /// A model type's members and methods as one line: `a: int; f: bool (int) const`.
  static std::string TypeShape(const ProfileType& t) {
    std::string text;
    for (const auto& [name, type] : t.members) text += (text.empty() ? "" : "; ") + name + ": " + type;
    for (const ProfileMethod& m : t.methods) {
      std::string params;
      for (const std::string& p : m.parameter_types) params += (params.empty() ? "" : ", ") + p;
      text += (text.empty() ? "" : "; ") + m.name + ": " + m.return_type + " (" + params + ")" +
              (m.is_const ? " const" : "");
    }
    return text.empty() ? "no members" : text;
  }

  void Types() {
    auto find = [](const Statechart& chart, const std::string& name) -> const ProfileType* {
      for (const ProfileType& t : chart.types) {
        if (t.name == name) return &t;
      }
      return nullptr;
    };
    for (const ProfileType& t : old_.types) {
      if (find(new_, t.name) == nullptr) Add(Subject::kType, Kind::kRemoved, t.name, "", t.cpp, "", t.origin);
    }
    for (const ProfileType& t : new_.types) {
      const ProfileType* o = find(old_, t.name);
      if (o == nullptr) {
        Add(Subject::kType, Kind::kAdded, t.name, "", "", t.cpp, t.origin);
        continue;
      }
      if (o->cpp != t.cpp) Add(Subject::kType, Kind::kChanged, t.name, "cpp", o->cpp, t.cpp, t.origin);
      if (o->header != t.header) Add(Subject::kType, Kind::kChanged, t.name, "header", o->header, t.header, t.origin);
      if (TypeShape(*o) != TypeShape(t)) {
        Add(Subject::kType, Kind::kChanged, t.name, "members", TypeShape(*o), TypeShape(t), t.origin);
      }
      if (o->doc != t.doc) Add(Subject::kType, Kind::kChanged, t.name, "doc", o->doc, t.doc, t.origin, false);
    }
  }

  void Roles() {
    auto find = [](const Statechart& chart, const std::string& name) -> const RoleDecl* {
      for (const RoleDecl& r : chart.roles) {
        if (r.name == name) return &r;
      }
      return nullptr;
    };
    for (const RoleDecl& r : old_.roles) {
      if (find(new_, r.name) == nullptr) {
        Add(Subject::kRole, Kind::kRemoved, r.name, "", std::to_string(r.id), "", r.origin);
      }
    }
    for (const RoleDecl& r : new_.roles) {
      const RoleDecl* o = find(old_, r.name);
      if (o == nullptr) {
        Add(Subject::kRole, Kind::kAdded, r.name, "", "", std::to_string(r.id), r.origin);
      } else if (o->id != r.id) {
        Add(Subject::kRole, Kind::kChanged, r.name, "id", std::to_string(o->id), std::to_string(r.id), r.origin);
      }
    }
  }

  const Statechart& old_;
  const Statechart& new_;
  std::vector<StateId> to_new_;  // old state id -> matched new state id, or kNoState
  std::vector<StateId> to_old_;
  ModelDiff diff_;
};

}  // namespace

bool ModelDiff::behavior_changed() const {
  for (const ModelChange& c : changes) {
    if (c.behavioral) return true;
  }
  return false;
}

const char* ChangeSubjectName(ModelChange::Subject subject) {
  switch (subject) {
    case Subject::kFramework: return "framework";
    case Subject::kState: return "state";
    case Subject::kTransition: return "transition";
    case Subject::kPriority: return "priority";
    case Subject::kVariable: return "variable";
    case Subject::kEvent: return "event";
    case Subject::kActivity: return "activity";
    case Subject::kType: return "type";
    case Subject::kRole: return "role";
  }
  return "state";
}

const char* ChangeKindName(ModelChange::Kind kind) {
  switch (kind) {
    case Kind::kAdded: return "added";
    case Kind::kRemoved: return "removed";
    case Kind::kChanged: return "changed";
  }
  return "changed";
}

ModelDiff DiffModels(const Statechart& old_chart, const Statechart& new_chart) {
  return Differ(old_chart, new_chart).Run();
}

}  // namespace kse
