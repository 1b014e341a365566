// The semantic difference of two checked statecharts (`kse diff`): what a reviewer must know changed.
#pragma once

#include <string>
#include <vector>

#include "model/source_location.h"
#include "model/statechart.h"

namespace kse {

/// One difference. `what` names the thing (a state path, `SCOPE: src -> tgt`, a variable name);
/// `before`/`after` are the old and new values ("" when there is none).
struct ModelChange {
  enum class Subject { kFramework, kState, kTransition, kPriority, kVariable, kEvent, kActivity, kType, kRole };
  enum class Kind { kAdded, kRemoved, kChanged };
  Subject subject = Subject::kState;
  Kind kind = Kind::kChanged;
  std::string what;
  std::string aspect;  // kChanged: which part ("kind", "name", "expression", "type", "init", "doc", ...)
  std::string before;
  std::string after;
  SourceRange origin;     // where to look: the new model's text, the old one's for removals
  bool behavioral = true;  // false for names and docs, which do not change what the agent does
};

/// All differences, grouped by subject in the order of ModelChange::Subject, then model order.
struct ModelDiff {
  std::vector<ModelChange> changes;

  /// True when some change alters what the statechart does (exit status 1 of `kse diff`).
  bool behavior_changed() const;
};

/// "state", "transition", "priority", "variable", "event", "activity", "type", "role", "framework".
const char* ChangeSubjectName(ModelChange::Subject subject);
/// "added", "removed", "changed".
const char* ChangeKindName(ModelChange::Kind kind);

/// Compares two statecharts. States are matched by name under matched parents, then a remaining
/// pair of the same kind, label and shape is taken as a rename; transitions by their matched ends
/// (and index); variables, events, activity bindings, the model's own types and message roles by
/// name. Source positions, comments,
/// formula order and expression spelling are not compared: they leave the behavior the same.
ModelDiff DiffModels(const Statechart& old_chart, const Statechart& new_chart);

}  // namespace kse
