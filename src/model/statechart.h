// The statechart model every stage shares: states in a tree, transitions, and bound annotations.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/profile.h"
#include "model/source_location.h"
#include "model/step_plan.h"
#include "model/trans_expr.h"

namespace kse {

enum class StateKind { kOr, kAnd, kBasic, kStart, kEnd, kCondition };

/// "or", "and", "basic", "start", "end", "condition" (the JSON spelling).
const char* StateKindName(StateKind kind);

using StateId = int;
inline constexpr StateId kNoState = -1;

/// One node of the state tree. The root is states[0].
struct State {
  StateKind kind = StateKind::kOr;
  std::string name;   // readable and unique among siblings: "Move", "(Play|NoPlay)+", "start"
  std::string label;  // the original positional Gaia label: "0.3.2"
  StateId parent = kNoState;
  std::vector<StateId> children;  // in template order
  SourceRange origin;             // the formula text this state came from
};

/// A blackboard variable declared by the annotations.
struct Variable {
  std::string name;
  std::string type;  // bool, int, double, string, or a profile type
  std::optional<std::string> init;  // C++-ready literal text, validated against the type
  std::string doc;
  SourceRange origin;
};

/// A declared event, with optional payload fields (name, type).
struct EventDecl {
  std::string name;
  std::vector<std::pair<std::string, std::string>> fields;
  SourceRange origin;
};

/// A message role (`roles:` in the annotations): a name for a MessageHub role id.
struct RoleDecl {
  std::string name;
  int id = 0;
  SourceRange origin;
};

/// How a basic state's activity is implemented.
struct ActivityBinding {
  enum class Kind { kProfile, kUser, kSkeleton };
  std::string state;     // basic state name (activity name)
  Kind kind = Kind::kSkeleton;
  std::string target;    // profile activity name, or the user function/file it calls
  std::string header;    // kUser: the header declaring `target` ("" = none)
  SourceRange origin;
};

/// An edge between two states, in creation order (the original's priority).
struct Transition {
  StateId source = kNoState;
  StateId target = kNoState;
  int index = 0;                    // 0 unless several transitions join the same pair
  SourceRange origin;               // the formula text that created it
  std::optional<TransExpr> expr;    // bound from the annotations; empty = unguarded
  std::string expr_text;            // the normalised text of expr ("" when unguarded)
  SourceRange expr_origin;          // where the annotation was written
};

/// A whole behavior.
struct Statechart {
  std::string name;          // the root formula's name: the agent
  std::string live_file;     // as shown in diagnostics
  std::string annotations_file;
  std::string framework;     // default framework from the annotations
  std::vector<State> states;
  std::vector<Transition> transitions;
  std::vector<Variable> variables;
  std::vector<EventDecl> events;
  std::vector<ActivityBinding> activities;
  std::vector<ProfileType> types;  // the model's own C++ types (`types:`), each with its header
  std::vector<RoleDecl> roles;     // message roles (`roles:`), name -> MessageHub role id
  StepPlan step_plan;              // set by the step-plan pass on a checked model (empty before)

  const State& state(StateId id) const { return states[static_cast<size_t>(id)]; }
  State& state(StateId id) { return states[static_cast<size_t>(id)]; }
  /// Unique path from the root: "wumpie/(Play|NoPlay)+/Play".
  std::string Path(StateId id) const;
  /// The state with that full path, or kNoState.
  StateId FindByPath(const std::string& path) const;
  /// Adds a state under `parent` (kNoState for the root) and returns its id.
  StateId AddState(StateKind kind, std::string name, std::string label, StateId parent, SourceRange origin);
};

}  // namespace kse
