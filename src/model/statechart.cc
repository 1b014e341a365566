// Statechart helpers: kind names, paths and construction.
#include "model/statechart.h"

#include <utility>

namespace kse {

const char* StateKindName(StateKind kind) {
  switch (kind) {
    case StateKind::kOr: return "or";
    case StateKind::kAnd: return "and";
    case StateKind::kBasic: return "basic";
    case StateKind::kStart: return "start";
    case StateKind::kEnd: return "end";
    case StateKind::kCondition: return "condition";
  }
  return "or";
}

std::string Statechart::Path(StateId id) const {
  std::string path = state(id).name;
  for (StateId p = state(id).parent; p != kNoState; p = state(p).parent) path = state(p).name + "/" + path;
  return path;
}

StateId Statechart::FindByPath(const std::string& path) const {
  for (size_t i = 0; i < states.size(); ++i) {
    if (Path(static_cast<StateId>(i)) == path) return static_cast<StateId>(i);
  }
  return kNoState;
}

StateId Statechart::AddState(StateKind kind, std::string state_name, std::string label, StateId parent,
                             SourceRange origin) {
  const StateId id = static_cast<StateId>(states.size());
  states.push_back(State{kind, std::move(state_name), std::move(label), parent, {}, std::move(origin)});
  if (parent != kNoState) state(parent).children.push_back(id);
  return id;
}

}  // namespace kse
