// The check-behavior analysis: warnings about statecharts that type-check but will not behave.
#pragma once

#include "model/diagnostics.h"
#include "model/statechart.h"

namespace kse {

/// Warns, never errs (`--werror` promotes): a CONDITION whose branches are all guarded and may all
/// be false (a possible stall); two unguarded transitions out of one state or CONDITION (only the
/// first can fire); an unguarded self-loop with no event (it spins); a guard that is constant
/// false; a state no transition can reach. Read-only.
void CheckBehavior(const Statechart& chart, DiagnosticSink& sink);

/// The constant value of a condition when it has one regardless of any variable: 1 true, 0 false,
/// -1 unknown. Used by the checks and the tests.
int ConstantTruth(const Expr& condition);

}  // namespace kse
