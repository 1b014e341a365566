// What a NAME.kse.yaml file says, as read (before its keys are bound to the statechart).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/source_location.h"
#include "model/statechart.h"
#include "model/trans_expr.h"

namespace kse {

/// One `transitions:` entry: `"SOURCE -> TARGET"` or `"SOURCE -> TARGET #N"` and its expression.
struct TransitionAnnotation {
  std::string key;         // as written
  std::string source_ref;  // a state path or any suffix of one
  std::string target_ref;
  int index = 0;           // the N of `#N` (1-based), 0 when absent
  SourceRange key_range;
  std::string text;        // the expression as written ("" = unguarded)
  SourceRange text_range;  // where the text starts
  std::optional<TransExpr> expr;  // nullopt when the text did not parse (already reported)
};

/// The whole file; every element keeps the YAML range it was read from.
struct Annotations {
  std::string file;  // as shown in diagnostics
  std::string framework;
  SourceRange framework_range;
  std::vector<Variable> variables;
  std::vector<EventDecl> events;
  std::vector<TransitionAnnotation> transitions;
  std::vector<ActivityBinding> activities;
  std::vector<ProfileType> types;  // the model's own C++ types, with their headers
  std::vector<RoleDecl> roles;
};

}  // namespace kse
