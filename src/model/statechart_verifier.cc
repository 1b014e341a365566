// VerifyStatechart: one pass over states and transitions; messages name states by path and label.
#include "model/statechart_verifier.h"

#include <string>
#include <vector>

namespace kse {
namespace {

class Verifier {
 public:
  Verifier(const Statechart& chart, DiagnosticSink& sink) : chart_(chart), sink_(sink) {}

  bool Run() {
    if (chart_.states.empty()) {
      sink_.Error(SourceRange{chart_.live_file, {}, {}}, "statechart '" + chart_.name + "' has no states");
      return false;
    }
    if (!CheckTree()) return false;  // paths are only safe to compute on a consistent tree
    for (size_t i = 0; i < chart_.states.size(); ++i) CheckState(static_cast<StateId>(i));
    CheckTransitions();
    return errors_ == 0;
  }

 private:
  bool Valid(StateId id) const { return id >= 0 && static_cast<size_t>(id) < chart_.states.size(); }

  std::string Describe(StateId id) const { return "'" + chart_.Path(id) + "' (" + chart_.state(id).label + ")"; }

  void Error(StateId id, const std::string& message) {
    ++errors_;
    const SourceRange range = Valid(id) ? chart_.state(id).origin : SourceRange{chart_.live_file, {}, {}};
    sink_.Error(range, message);
  }

  bool CheckTree() {
    const int before = errors_;
    if (chart_.states[0].parent != kNoState) Error(0, "the first state must be the root, but it has a parent");
    if (chart_.states[0].kind != StateKind::kOr) {
      Error(0, "the root state '" + chart_.states[0].name + "' must be an OR-state, found " +
                   StateKindName(chart_.states[0].kind));
    }
    std::vector<int> seen(chart_.states.size(), 0);
    for (size_t i = 0; i < chart_.states.size(); ++i) {
      const State& s = chart_.states[i];
      if (i > 0 && s.parent == kNoState) {
        Error(static_cast<StateId>(i), "state '" + s.name + "' has no parent: a statechart has exactly one root");
      } else if (i > 0 && (!Valid(s.parent) || s.parent == static_cast<StateId>(i))) {
        Error(static_cast<StateId>(i), "state '" + s.name + "' has an invalid parent id " + std::to_string(s.parent));
      }
      for (StateId c : s.children) {
        if (!Valid(c) || chart_.state(c).parent != static_cast<StateId>(i)) {
          Error(static_cast<StateId>(i),
                "state '" + s.name + "' lists child " + std::to_string(c) + " whose parent is not this state");
        } else {
          ++seen[static_cast<size_t>(c)];
        }
      }
    }
    for (size_t i = 1; i < chart_.states.size(); ++i) {
      if (chart_.states[i].parent != kNoState && seen[i] != 1) {
        Error(static_cast<StateId>(i), "state '" + chart_.states[i].name + "' appears " + std::to_string(seen[i]) +
                                           " times in its parent's children, expected once");
      }
    }
    // A cycle in parent links would make paths loop forever.
    for (size_t i = 0; errors_ == before && i < chart_.states.size(); ++i) {
      StateId p = chart_.states[i].parent;
      for (size_t steps = 0; p != kNoState; ++steps, p = chart_.state(p).parent) {
        if (steps > chart_.states.size()) {
          Error(static_cast<StateId>(i), "state '" + chart_.states[i].name + "' is its own ancestor");
          break;
        }
      }
    }
    return errors_ == before;
  }

  void CheckState(StateId id) {
    const State& s = chart_.state(id);
    int starts = 0;
    int ends = 0;
    for (StateId c : s.children) {
      starts += chart_.state(c).kind == StateKind::kStart;
      ends += chart_.state(c).kind == StateKind::kEnd;
    }
    switch (s.kind) {
      case StateKind::kOr:
        if (starts != 1) {
          Error(id, "OR-state " + Describe(id) + " must have exactly one START, found " + std::to_string(starts));
        }
        if (ends > 1)
          Error(id, "OR-state " + Describe(id) + " has " + std::to_string(ends) + " ENDs, at most one allowed");
        break;
      case StateKind::kAnd:
        if (s.children.empty()) Error(id, "AND-state " + Describe(id) + " has no regions");
        for (StateId c : s.children) {
          if (chart_.state(c).kind != StateKind::kOr) {
            Error(c, "region " + Describe(c) + " of AND-state '" + s.name + "' must be an OR-state, found " +
                         StateKindName(chart_.state(c).kind));
          }
        }
        break;
      default:
        if (!s.children.empty()) {
          Error(id, std::string(StateKindName(s.kind)) + " state " + Describe(id) + " cannot have children");
        }
    }
  }

  void CheckTransitions() {
    for (size_t i = 0; i < chart_.transitions.size(); ++i) {
      const Transition& t = chart_.transitions[i];
      if (!Valid(t.source) || !Valid(t.target)) {
        Error(kNoState, "transition " + std::to_string(i) + " joins a state that does not exist");
        continue;
      }
      if (chart_.state(t.target).kind == StateKind::kStart) {
        Error(t.target, "START " + Describe(t.target) + " is the target of a transition from " + Describe(t.source));
      }
      if (chart_.state(t.source).kind == StateKind::kEnd) {
        Error(t.source, "END " + Describe(t.source) + " is the source of a transition to " + Describe(t.target));
      }
      if (chart_.state(t.source).parent != chart_.state(t.target).parent) {
        sink_.Warning(t.origin, "transition " + Describe(t.source) + " -> " + Describe(t.target) +
                                    " joins states of different parents");
      }
    }
  }

  const Statechart& chart_;
  DiagnosticSink& sink_;
  int errors_ = 0;
};

}  // namespace

bool VerifyStatechart(const Statechart& chart, DiagnosticSink& sink) { return Verifier(chart, sink).Run(); }

bool CheckRuntimeDepth(const Statechart& chart, DiagnosticSink& sink) {
  for (const State& s : chart.states) {
    int ancestors = 0;
    for (StateId p = s.parent; p != kNoState; p = chart.states[static_cast<size_t>(p)].parent) ++ancestors;
    if (ancestors >= kRuntimeMaxDepth) {
      sink.Error(s.origin, "state '" + s.name + "' is nested " + std::to_string(ancestors) +
                               " levels deep; the kse runtime supports at most " + std::to_string(kRuntimeMaxDepth - 1));
      return false;
    }
  }
  return true;
}

}  // namespace kse
