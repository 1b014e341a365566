// Structural invariants of a statechart (KSE's audits), checked after every pass and before emission.
#pragma once

#include "model/diagnostics.h"
#include "model/statechart.h"

namespace kse {

/// Reports every broken invariant to `sink` and returns true when there is none:
/// states[0] is the only root and an OR; parent and child lists agree; every OR has exactly one
/// START and at most one END; a START is never a target and an END never a source; AND children
/// are ORs and an AND has at least one; pseudo-states and basic states have no children;
/// transitions join existing states. A transition whose ends have different parents is a warning.
bool VerifyStatechart(const Statechart& chart, DiagnosticSink& sink);

/// kse::rt::kMaxDepth: the runtime refuses, at start, a state with this many ancestors.
inline constexpr int kRuntimeMaxDepth = 16;

/// Reports the first state the runtime would refuse for its nesting and returns true when there is
/// none: `kse check` (CheckTypes) and the C++ emitter must agree on what the runtime accepts.
bool CheckRuntimeDepth(const Statechart& chart, DiagnosticSink& sink);

}  // namespace kse
