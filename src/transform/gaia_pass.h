// The Gaia pass: liveness formulas -> statechart with the ASEME operator templates (docs/gaia-templates.md).
#pragma once

#include <optional>

#include "model/diagnostics.h"
#include "model/liveness_ast.h"
#include "model/statechart.h"

namespace kse {

/// Deepest state tree the pass builds (capabilities nest); deeper is an error, not a stack overflow.
inline constexpr int kMaxStateDepth = 256;
/// Most states the pass builds (a capability expands once per use, so size can grow quickly).
inline constexpr int kMaxStates = 200000;

/// Bounds of one run (tests lower them to stay fast).
struct GaiaLimits {
  int max_depth = kMaxStateDepth;
  int max_states = kMaxStates;
};

/// Expands `ast` (which must have no errors) into a statechart, exactly as the original KSE did:
/// labels `0`, `0.1`, ..., template children and transitions in the original order, unary operators
/// applied in place when they are a whole right-hand side or a group's whole content. Pure: no state
/// survives a call. Returns nullopt after reporting to `sink` when the model is too deep or too big.
///
/// State names (unique among siblings, stable when unrelated parts of the model change):
///   - a basic activity or capability: its name (`init`, `Move`);
///   - an anonymous composite: its normalised text (`(Play|NoPlay)+`, `[StandUp]`, `a||b`);
///   - pseudo-states by role: `start`, `end`, `choice` (a CONDITION);
///   - the OR regions of an AND: `region1`, `region2`, ...;
///   - a name already taken among the siblings gets `#2`, `#3`, ... in creation order (`a`, `a#2`);
///     an activity named `start`, `end` or `choice` always gets a suffix (`end#2`): the pseudo-state
///     keeps the plain role name.
std::optional<Statechart> RunGaiaPass(const LivenessAst& ast, DiagnosticSink& sink, const GaiaLimits& limits = {});

}  // namespace kse
