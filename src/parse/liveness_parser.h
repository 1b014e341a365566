// The `.live` facade: ANTLR in, our LivenessAst and Diagnostics out (no ANTLR type leaves src/parse).
#pragma once

#include <string>

#include "model/diagnostics.h"
#include "model/liveness_ast.h"

namespace kse {

/// Deepest nesting of brackets and operators a formula may have; deeper input is an error, not a crash.
inline constexpr int kMaxLivenessNesting = 256;

/// Most copies `|x~|n` may ask for.
inline constexpr int kMaxParallelCopies = 10000;

/// Parses a whole `.live` text. `file` names it in diagnostics. Every line is parsed on its own, so
/// each bad line gives one error and the others are still checked; afterwards the model checks of
/// liveness_checks.h run (duplicates, recursion, unused formulas). Lines that fail are left out.
LivenessAst ParseLiveness(const std::string& text, const std::string& file, DiagnosticSink& sink);

}  // namespace kse
