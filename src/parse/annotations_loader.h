// Reads NAME.kse.yaml (variables, events, transition expressions, activity bindings) with yaml-cpp.
#pragma once

#include <optional>
#include <string>

#include "model/annotations.h"
#include "model/diagnostics.h"

namespace kse {

/// Parses `text` (the contents of `display_name`). Every problem is reported with the YAML line and
/// column; expressions are parsed too, each error pointing inside the expression. Returns nullopt
/// only when the file is not YAML or not a mapping; otherwise the valid parts, with errors reported.
std::optional<Annotations> LoadAnnotations(const std::string& text, const std::string& display_name,
                                           DiagnosticSink& sink);

/// Splits a transition key `"A -> B"` / `"A -> B #2"`; false when it has no `->`.
bool SplitTransitionKey(const std::string& key, std::string& source, std::string& target, int& index);

/// The built-in variable types.
bool IsBuiltinType(const std::string& type);

}  // namespace kse
