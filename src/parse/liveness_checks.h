// Whole-file checks of a parsed `.live`: a root exists, no name defined twice, no recursion, no unused formula.
#pragma once

#include "model/diagnostics.h"
#include "model/liveness_ast.h"

namespace kse {

/// Reports, in this order: a file without formulas; each formula defined again (with a note at the
/// first definition); each recursive reference (`a -> b -> a`); each formula the root never uses
/// (warning; only when every formula parsed, since a broken one may hide references).
void CheckLiveness(const LivenessAst& ast, DiagnosticSink& sink);

}  // namespace kse
