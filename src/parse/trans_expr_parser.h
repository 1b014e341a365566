// Facade of the generated TransExpr parser: text -> kse::TransExpr, errors as kse diagnostics.
#pragma once

#include <optional>
#include <string_view>

#include "model/diagnostics.h"
#include "model/source_location.h"
#include "model/trans_expr.h"

namespace kse {

/// Parses `event[condition]/actions`. `start` is where the text's first character sits in its file
/// (a YAML scalar, say); every range in the result and every diagnostic is mapped from there.
/// Returns nullopt after reporting to `sink` when the text is not a valid expression.
std::optional<TransExpr> ParseTransExpr(std::string_view text, const SourceRange& start, DiagnosticSink& sink);

/// The longest timer duration `TimeoutAction.t.MS` accepts, in milliseconds.
inline constexpr long long kMaxTimeoutMs = 2147483647;

}  // namespace kse
